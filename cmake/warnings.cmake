# The warnings of hawser's own code (INTERFACE target, linked PRIVATE by every target).
# HAWSER_WERROR makes them errors: on in CI (`make test` passes it when the environment has
# CI=true), off for users, whose compiler may warn where CI's does not.
option(HAWSER_WERROR "Treat hawser's compiler warnings as errors (CI)" OFF)

add_library(hawser_warnings INTERFACE)
target_compile_options(hawser_warnings INTERFACE
    $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion>)
if(HAWSER_WERROR)
    target_compile_options(hawser_warnings INTERFACE $<$<CXX_COMPILER_ID:GNU,Clang>:-Werror>)
endif()
