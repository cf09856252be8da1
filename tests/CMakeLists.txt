find_package(GTest REQUIRED)
include(GoogleTest)

# Public data sets too large for tests/data, beside the repository (tests/support/shared_data.hpp:
# the tests that need them are skipped without them, and fail in CI).
set(HAWSER_SHARED_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data"
    CACHE PATH "The shared data folder of the tests")
if(NOT IS_DIRECTORY "${HAWSER_SHARED_DATA_DIR}")
    if("$ENV{CI}" STREQUAL "true")
        message(WARNING "The shared data folder ${HAWSER_SHARED_DATA_DIR} is absent: the tests "
                        "that need it will fail (CI=true)")
    else()
        message(WARNING "The shared data folder ${HAWSER_SHARED_DATA_DIR} is absent: the tests "
                        "that need it will be skipped")
    endif()
endif()

add_library(hawser_test_support INTERFACE)
target_include_directories(hawser_test_support INTERFACE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(hawser_test_support INTERFACE
    HAWSER_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
    HAWSER_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    HAWSER_SHARED_DATA_DIR="${HAWSER_SHARED_DATA_DIR}")

# One executable per tier; the tier is the ctest label.
# hawser_test_tier(NAME LABEL GLOB... [EXCLUDE REGEX]): the sources matching the GLOBs, less those
# matching REGEX.
function(hawser_test_tier name label)
    cmake_parse_arguments(tier "" "EXCLUDE" "" ${ARGN})
    file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${tier_UNPARSED_ARGUMENTS})
    if(tier_EXCLUDE)
        list(FILTER sources EXCLUDE REGEX "${tier_EXCLUDE}")
    endif()
    if(NOT sources)
        return()
    endif()
    add_executable(${name} ${sources})
    target_link_libraries(${name} PRIVATE hawser_core hawser_test_support hawser_warnings
                                          GTest::gtest GTest::gtest_main GTest::gmock)
    if(HAWSER_PCH AND TARGET hawser_unit_tests AND NOT name STREQUAL "hawser_unit_tests")
        # The same flags as the unit tests: their precompiled header serves.
        target_precompile_headers(${name} REUSE_FROM hawser_unit_tests)
    else()
        hawser_precompile_headers(${name} PRIVATE ${hawser_pch_library} ${hawser_pch_tests})
    endif()
    if(HAWSER_SANITIZE AND label STREQUAL "unit")
        # Under the sanitizers a process costs about a second to start (shadow memory), so one
        # ctest test per GoogleTest test would take 20 times as long as the tests themselves
        # (490 s against 26 s in one process): the unit tests run as two shards, label
        # `sanitized` (`make asan`).
        foreach(shard 0 1)
            add_test(NAME ${name}_sanitized_${shard} COMMAND ${name} --gtest_brief=1)
            set_tests_properties(${name}_sanitized_${shard} PROPERTIES
                LABELS sanitized
                ENVIRONMENT "GTEST_TOTAL_SHARDS=2;GTEST_SHARD_INDEX=${shard};LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/sanitizer/lsan.supp:print_suppressions=0")
        endforeach()
    else()
        gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
    endif()
endfunction()

# The MAIS input system's tests link its library (and libedit) and build on their own: declared
# before the unit tests, so that they have a precompiled header of their own instead of waiting
# for the unit tests' one.
hawser_test_tier(hawser_mais_tests unit ${CMAKE_CURRENT_SOURCE_DIR}/unit/mais/*.cpp)
target_link_libraries(hawser_mais_tests PRIVATE hawser_mais)
target_compile_definitions(hawser_mais_tests PRIVATE
    HAWSER_MAIS_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}/mais")
hawser_test_tier(hawser_unit_tests unit ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp
                 EXCLUDE "/unit/mais/")
target_link_libraries(hawser_unit_tests PRIVATE hawser_cli) # tests/unit/cli
hawser_test_tier(hawser_validation_tests validation ${CMAKE_CURRENT_SOURCE_DIR}/validation/*.cpp)
hawser_test_tier(hawser_long_tests long ${CMAKE_CURRENT_SOURCE_DIR}/long/*.cpp)

# Layers are used one way (architecture.md): a folder may include only from layers above it.
add_test(NAME layering
         COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-layering.sh ${PROJECT_SOURCE_DIR}/src/hawser)
set_tests_properties(layering PROPERTIES LABELS unit)

# Every C++ file of the repository as .clang-format says (`make format` fixes a drift); skipped
# (77) without the pinned clang-format, except in CI.
add_test(NAME format COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-format.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(format PROPERTIES LABELS unit SKIP_RETURN_CODE 77)

# The whole command line on the shipped example: every subcommand runs and writes valid output.
add_test(NAME example_semi_400m
         COMMAND ${PROJECT_SOURCE_DIR}/scripts/run-example.sh $<TARGET_FILE:hawser>
                 ${PROJECT_SOURCE_DIR}/examples/semi-400m ${CMAKE_CURRENT_BINARY_DIR}/example-out)
set_tests_properties(example_semi_400m PROPERTIES LABELS regression)

add_test(NAME cli_check_reports_every_problem
         COMMAND ${PROJECT_SOURCE_DIR}/tests/cli/check_reports_every_problem.sh $<TARGET_FILE:hawser>
                 ${PROJECT_SOURCE_DIR}/tests/data/cases/broken/case.toml)
set_tests_properties(cli_check_reports_every_problem PROPERTIES LABELS regression)

add_test(NAME cli_spectrum_command
         COMMAND ${PROJECT_SOURCE_DIR}/tests/cli/spectrum_command.sh $<TARGET_FILE:hawser>)
set_tests_properties(cli_spectrum_command PROPERTIES LABELS regression)

add_test(NAME cli_convert_round_trip
         COMMAND ${PROJECT_SOURCE_DIR}/tests/cli/convert_round_trip.sh $<TARGET_FILE:hawser>
                 ${PROJECT_SOURCE_DIR}/tests/data ${CMAKE_CURRENT_BINARY_DIR}/convert-out)
set_tests_properties(cli_convert_round_trip PROPERTIES LABELS regression)

add_test(NAME cli_forces_command
         COMMAND ${PROJECT_SOURCE_DIR}/tests/cli/forces_command.sh $<TARGET_FILE:hawser>
                 ${PROJECT_SOURCE_DIR}/tests/data/cases/fixed-force/case.toml)
set_tests_properties(cli_forces_command PROPERTIES LABELS regression)

add_test(NAME cli_mooring_statics
         COMMAND ${PROJECT_SOURCE_DIR}/tests/cli/mooring_statics.sh $<TARGET_FILE:hawser>
                 ${PROJECT_SOURCE_DIR}/examples/semi-400m/case.toml)
set_tests_properties(cli_mooring_statics PROPERTIES LABELS regression)

add_test(NAME cli_moves_command
         COMMAND ${PROJECT_SOURCE_DIR}/tests/cli/moves_command.sh $<TARGET_FILE:hawser>
                 ${PROJECT_SOURCE_DIR}/examples/semi-400m/case.toml
                 ${CMAKE_CURRENT_BINARY_DIR}/moves-out)
set_tests_properties(cli_moves_command PROPERTIES LABELS regression)

add_test(NAME cli_optimise_command
         COMMAND ${PROJECT_SOURCE_DIR}/tests/cli/optimise_command.sh $<TARGET_FILE:hawser>
                 ${PROJECT_SOURCE_DIR}/examples/semi-400m/case.toml
                 ${PROJECT_SOURCE_DIR}/examples/semi-400m/case-6dof.toml)
set_tests_properties(cli_optimise_command PROPERTIES LABELS regression)

add_test(NAME cli_motion_command
         COMMAND ${PROJECT_SOURCE_DIR}/tests/cli/motion_command.sh $<TARGET_FILE:hawser>
                 ${PROJECT_SOURCE_DIR}/examples/semi-400m/case.toml
                 ${CMAKE_CURRENT_BINARY_DIR}/motion-out)
set_tests_properties(cli_motion_command PROPERTIES LABELS regression)

add_test(NAME cli_plot_command
         COMMAND ${PROJECT_SOURCE_DIR}/tests/cli/plot_command.sh $<TARGET_FILE:hawser>
                 ${PROJECT_SOURCE_DIR}/examples/semi-400m/case.toml
                 ${CMAKE_CURRENT_BINARY_DIR}/plot-out)
set_tests_properties(cli_plot_command PROPERTIES LABELS regression TIMEOUT 300)

add_test(NAME cli_distances_command
         COMMAND ${PROJECT_SOURCE_DIR}/tests/cli/distances_command.sh $<TARGET_FILE:hawser>
                 ${PROJECT_SOURCE_DIR}/examples/semi-400m/case.toml
                 ${CMAKE_CURRENT_BINARY_DIR}/distances-out)
set_tests_properties(cli_distances_command PROPERTIES LABELS regression)

add_test(NAME cli_line_dynamics_command
         COMMAND ${PROJECT_SOURCE_DIR}/tests/cli/line_dynamics_command.sh $<TARGET_FILE:hawser>
                 ${PROJECT_SOURCE_DIR}/examples/semi-400m/case.toml
                 ${CMAKE_CURRENT_BINARY_DIR}/line-dynamics-out)
set_tests_properties(cli_line_dynamics_command PROPERTIES LABELS regression)

# Golden files of whole analyses (tests/regression/README.md): one test per file, picked up by the
# glob, so a new golden file needs no edit here (CONFIGURE_DEPENDS re-globs at build time).
file(GLOB hawser_golden_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/regression/*/*.json)
foreach(golden ${hawser_golden_files})
    get_filename_component(golden_name ${golden} NAME_WE)
    get_filename_component(golden_case ${golden} DIRECTORY)
    get_filename_component(golden_case ${golden_case} NAME)
    add_test(NAME golden_${golden_case}_${golden_name}
             COMMAND ${PROJECT_SOURCE_DIR}/scripts/golden.py compare ${golden}
                     --hawser $<TARGET_FILE:hawser>)
    set_tests_properties(golden_${golden_case}_${golden_name} PROPERTIES LABELS regression)
endforeach()

# The comparator itself, on saved outputs: a 1 % change of an LF standard deviation or of a line
# tension fails and is named, an unchanged copy passes.
add_test(NAME golden_comparator_self_test
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/regression/test_golden.py)
set_tests_properties(golden_comparator_self_test PROPERTIES LABELS unit)

# Every exit code of the command line (README, "Exit codes"), and requests beyond a limit refused
# at once.
add_test(NAME cli_exit_codes
         COMMAND ${PROJECT_SOURCE_DIR}/tests/cli/exit_codes.sh $<TARGET_FILE:hawser>
                 ${PROJECT_SOURCE_DIR}/examples/semi-400m ${PROJECT_SOURCE_DIR}/tests/data/cases
                 ${CMAKE_CURRENT_BINARY_DIR}/exit-codes-out)
set_tests_properties(cli_exit_codes PROPERTIES LABELS regression TIMEOUT 120)

# The Python module (tests/python, pytest): every function against the command line's JSON, the
# errors, the threads. One ctest test per file, so that they run side by side.
if(HAWSER_PYTHON)
    execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest, numpy"
                    RESULT_VARIABLE hawser_pytest_missing OUTPUT_QUIET ERROR_QUIET)
    if(hawser_pytest_missing)
        message(WARNING "${Python3_EXECUTABLE} lacks pytest or numpy: the Python module's tests "
                        "will fail (Debian: python3-pytest, python3-numpy)")
    endif()
    file(GLOB hawser_python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
    foreach(test_file ${hawser_python_tests})
        get_filename_component(test_name ${test_file} NAME_WE)
        add_test(NAME python_${test_name}
                 COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test_file})
        set_tests_properties(python_${test_name} PROPERTIES
            LABELS regression
            ENVIRONMENT "PYTHONPATH=$<TARGET_FILE_DIR:hawser_python>;HAWSER_EXECUTABLE=$<TARGET_FILE:hawser>")
    endforeach()
endif()

# `hawser assess`: its exit codes and outputs.
add_test(NAME cli_assess_command
         COMMAND ${PROJECT_SOURCE_DIR}/tests/cli/assess_command.sh $<TARGET_FILE:hawser>
                 ${PROJECT_SOURCE_DIR}/examples/semi-400m ${CMAKE_CURRENT_BINARY_DIR}/assess-out)
set_tests_properties(cli_assess_command PROPERTIES LABELS regression TIMEOUT 300)

# `hawser lts`: killed at random points and resumed, the files of an uninterrupted run.
add_test(NAME cli_lts_command
         COMMAND ${PROJECT_SOURCE_DIR}/tests/cli/lts_command.sh $<TARGET_FILE:hawser>
                 ${PROJECT_SOURCE_DIR}/examples/semi-400m ${CMAKE_CURRENT_BINARY_DIR}/lts-out)
set_tests_properties(cli_lts_command PROPERTIES LABELS regression TIMEOUT 300)

# The menu program (`hawser` without a command) on the shipped example: in batch from a macro
# file, its equilibrium position and line tensions against the command line's; the same session
# typed in a real terminal (tmux; skipped without it); a wrong answer in batch ends with status 1.
add_test(NAME mais_menu_session
         COMMAND ${PROJECT_SOURCE_DIR}/tests/mais/menu_session.sh $<TARGET_FILE:hawser>
                 ${PROJECT_SOURCE_DIR}/examples/semi-400m ${CMAKE_CURRENT_BINARY_DIR}/mais-session-out)
set_tests_properties(mais_menu_session PROPERTIES LABELS regression TIMEOUT 300)
add_test(NAME mais_lts_session
         COMMAND ${PROJECT_SOURCE_DIR}/tests/mais/lts_session.sh $<TARGET_FILE:hawser>
                 ${PROJECT_SOURCE_DIR}/examples/semi-400m ${CMAKE_CURRENT_BINARY_DIR}/mais-lts-out)
set_tests_properties(mais_lts_session PROPERTIES LABELS regression TIMEOUT 300)
add_test(NAME mais_menu_items
         COMMAND ${PROJECT_SOURCE_DIR}/tests/mais/menu_items.sh $<TARGET_FILE:hawser>
                 ${PROJECT_SOURCE_DIR}/examples/semi-400m ${CMAKE_CURRENT_BINARY_DIR}/mais-items-out)
set_tests_properties(mais_menu_items PROPERTIES LABELS regression TIMEOUT 300)
add_test(NAME mais_draw_session
         COMMAND ${PROJECT_SOURCE_DIR}/tests/mais/draw_session.sh $<TARGET_FILE:hawser>
                 ${PROJECT_SOURCE_DIR}/examples/semi-400m ${CMAKE_CURRENT_BINARY_DIR}/mais-draw-out)
set_tests_properties(mais_draw_session PROPERTIES LABELS regression TIMEOUT 300)
add_test(NAME mais_menu_scenarios
         COMMAND ${PROJECT_SOURCE_DIR}/tests/mais/menu_scenarios.sh $<TARGET_FILE:hawser>
                 ${PROJECT_SOURCE_DIR}/examples/semi-400m ${CMAKE_CURRENT_BINARY_DIR}/mais-scenarios-out)
set_tests_properties(mais_menu_scenarios PROPERTIES LABELS regression TIMEOUT 300)
add_test(NAME mais_distances_session
         COMMAND ${PROJECT_SOURCE_DIR}/tests/mais/distances_session.sh $<TARGET_FILE:hawser>
                 ${PROJECT_SOURCE_DIR}/examples/semi-400m ${CMAKE_CURRENT_BINARY_DIR}/mais-distances-out)
set_tests_properties(mais_distances_session PROPERTIES LABELS regression TIMEOUT 300)
add_test(NAME mais_optimise_session
         COMMAND ${PROJECT_SOURCE_DIR}/tests/mais/optimise_session.sh $<TARGET_FILE:hawser>
                 ${PROJECT_SOURCE_DIR}/examples/semi-400m ${CMAKE_CURRENT_BINARY_DIR}/mais-optimise-out)
set_tests_properties(mais_optimise_session PROPERTIES LABELS regression TIMEOUT 300)
add_test(NAME mais_mutated_macros
         COMMAND ${PROJECT_SOURCE_DIR}/tests/mais/mutated_macros.sh $<TARGET_FILE:hawser>
                 ${PROJECT_SOURCE_DIR}/examples/semi-400m ${CMAKE_CURRENT_BINARY_DIR}/mais-mutated-out)
set_tests_properties(mais_mutated_macros PROPERTIES LABELS regression TIMEOUT 900)
add_test(NAME mais_menu_tmux
         COMMAND ${PROJECT_SOURCE_DIR}/tests/mais/menu_tmux.sh $<TARGET_FILE:hawser>
                 ${PROJECT_SOURCE_DIR}/examples/semi-400m ${CMAKE_CURRENT_BINARY_DIR}/mais-tmux-out)
set_tests_properties(mais_menu_tmux PROPERTIES LABELS regression TIMEOUT 300
                     SKIP_REGULAR_EXPRESSION "SKIPPED: tmux is not installed")

if(HAWSER_MPI)
    # `hawser lts` over MPI ranks: 3 ranks, 1 rank and threads give the same files; a killed
    # 3-rank job resumes from rank 0's store.
    add_test(NAME cli_lts_mpi
             COMMAND ${PROJECT_SOURCE_DIR}/tests/cli/lts_mpi.sh $<TARGET_FILE:hawser>
                     ${PROJECT_SOURCE_DIR}/examples/semi-400m ${CMAKE_CURRENT_BINARY_DIR}/lts-mpi-out)
    set_tests_properties(cli_lts_mpi PROPERTIES LABELS regression TIMEOUT 300)
endif()
