# The warnings of hawser's own code (INTERFACE target, linked PRIVATE by every target).
# HAWSER_WERROR makes them errors: on in CI (`make test` passes it when the environment has
# CI=true), off for users, whose compiler may warn where CI's does not.
option(HAWSER_WERROR "Treat hawser's compiler warnings as errors (CI)" OFF)

add_library(hawser_warnings INTERFACE)
target_compile_options(hawser_warnings INTERFACE
    $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion>)
# GCC 12's -Warray-bounds and -Wstringop-overflow fire inside libstdc++'s own std::string copies
# at -O2 and above (GCC bug 105651, fixed in 13): warnings about the standard library, not about
# hawser's code.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    target_compile_options(hawser_warnings INTERFACE -Wno-array-bounds -Wno-stringop-overflow)
endif()
if(HAWSER_WERROR)
    target_compile_options(hawser_warnings INTERFACE $<$<CXX_COMPILER_ID:GNU,Clang>:-Werror>)
endif()
