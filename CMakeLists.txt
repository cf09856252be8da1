cmake_minimum_required(VERSION 3.25)
project(hawser VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(HAWSER_BUILD_TESTS "Build the tests" ${PROJECT_IS_TOP_LEVEL})
option(HAWSER_BUILD_BENCH "Build the benchmarks" ${PROJECT_IS_TOP_LEVEL})
option(HAWSER_BUILD_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(HAWSER_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(HAWSER_PCH "Precompile the third-party headers most sources include" ON)
option(HAWSER_UNITY_BUILD "Compile the library and the command line in batches of sources" ON)
set(HAWSER_UNITY_BATCH_SIZE 8 CACHE STRING "Sources per batch of the unity build")

include(cmake/warnings.cmake)
include(cmake/pch.cmake)
include(cmake/unity.cmake)
include(cmake/python.cmake)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(tomlplusplus 3 REQUIRED)
find_package(TBB REQUIRED)
find_package(SQLite3 REQUIRED) # the result store of a long-term simulation
# COIN-OR Clp: the linear programmes of the tension optimisation (mooring/optimisation.cpp).
find_package(PkgConfig REQUIRED)
pkg_check_modules(CLP REQUIRED IMPORTED_TARGET clp)
# `hawser lts` over the ranks of an MPI job (clusters): on when MPI is found, so every build that
# can have it does; only the MPI runner's source and the executables that link it see MPI.
# (FindMPI's C component needs the C language, for its test program only.)
include(CheckLanguage)
check_language(C)
if(CMAKE_C_COMPILER)
    enable_language(C)
    find_package(MPI COMPONENTS C QUIET)
endif()
option(HAWSER_MPI "Build `hawser lts` over MPI ranks (needs MPI, e.g. libopenmpi-dev)" ${MPI_C_FOUND})
if(HAWSER_MPI AND NOT MPI_C_FOUND)
    message(FATAL_ERROR "HAWSER_MPI is ON but MPI was not found (libopenmpi-dev)")
endif()

if(HAWSER_BUILD_FUZZ)
    # Coverage instrumentation for the whole library; the fuzz targets link the fuzzer driver.
    add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
    add_link_options(-fsanitize=address,undefined)
endif()
if(HAWSER_SANITIZE)
    # No recovery: undefined behaviour aborts the test that meets it instead of only printing.
    add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all
                        -fno-omit-frame-pointer)
    add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
endif()

# One library for every layer; the `layering` test keeps the layers apart.
file(GLOB_RECURSE hawser_core_sources CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/src/hawser/*.cpp)
list(FILTER hawser_core_sources EXCLUDE REGEX "/src/hawser/(cli|python|mais)/")
list(FILTER hawser_core_sources EXCLUDE REGEX "/src/hawser/lts/mpi_runner\\.cpp$")
list(FILTER hawser_core_sources EXCLUDE REGEX "/src/hawser/report/plot_render\\.cpp$")
if(HAWSER_BUILD_FUZZ)
    # The fuzz targets exercise the readers: build, instrumented, only the layers readers use
    # (the domain types of mooring/ and linedyn/, not their analyses), which keeps `make test`
    # short.
    list(FILTER hawser_core_sources EXCLUDE REGEX "/src/hawser/(loads|response|report|tension|linedyn|analysis|lts)/")
    list(FILTER hawser_core_sources EXCLUDE REGEX "/src/hawser/mooring/[^/]*\\.cpp$")
    list(APPEND hawser_core_sources ${PROJECT_SOURCE_DIR}/src/hawser/mooring/system.cpp
                ${PROJECT_SOURCE_DIR}/src/hawser/linedyn/transfer_table.cpp)
endif()
add_library(hawser_core STATIC ${hawser_core_sources})
# The version in the fingerprint of a long-term simulation's result store (a store made by
# another version is another run).
target_compile_definitions(hawser_core PUBLIC HAWSER_VERSION="${PROJECT_VERSION}")
target_include_directories(hawser_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_compile_features(hawser_core PUBLIC cxx_std_20)
target_link_libraries(hawser_core
                      PUBLIC Eigen3::Eigen fmt::fmt Boost::headers nlohmann_json::nlohmann_json
                             tomlplusplus::tomlplusplus
                             # Public: its debug definitions must reach the sources that reuse
                             # the library's precompiled header.
                             TBB::tbb
                      PRIVATE hawser_warnings SQLite::SQLite3 PkgConfig::CLP)
# Only the optimisation's source sees Clp's headers (and their macros): it is compiled alone.
set_source_files_properties(${PROJECT_SOURCE_DIR}/src/hawser/mooring/optimisation.cpp
                            PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
hawser_precompile_headers(hawser_core PRIVATE ${hawser_pch_library})
hawser_unity_build(hawser_core)

# The renderer of the plots (report/plot_render.hpp) as a library of its own, so that only its
# users (the command line, the menu program, the tests) link PLplot and its cairo drivers; the
# figures' data (report/plot_figure.hpp) are in the core library. Without PLplot the renderer
# says so (NotApplicable) and `hawser plot --data` still writes the figures' data.
find_package(PkgConfig QUIET)
if(PKG_CONFIG_FOUND)
    pkg_check_modules(PLPLOT QUIET IMPORTED_TARGET plplot)
endif()
add_library(hawser_plot STATIC ${PROJECT_SOURCE_DIR}/src/hawser/report/plot_render.cpp)
target_link_libraries(hawser_plot PUBLIC hawser_core PRIVATE hawser_warnings)
if(PLPLOT_FOUND)
    target_link_libraries(hawser_plot PRIVATE PkgConfig::PLPLOT)
    target_compile_definitions(hawser_plot PRIVATE HAWSER_HAVE_PLPLOT=1)
else()
    message(STATUS "PLplot not found (libplplot-dev, plplot-driver-cairo): hawser draws no plots")
endif()

# The MAIS input system (the interactive menu program's input: prompts, macro files, batch) as a
# library of its own, so that only its users link libedit, the line editor of a terminal session
# (BSD licence). Without libedit the terminal is read with std::getline.
file(GLOB hawser_mais_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/hawser/mais/*.cpp)
add_library(hawser_mais STATIC ${hawser_mais_sources})
# The DRAW items render with hawser_plot.
target_link_libraries(hawser_mais PUBLIC hawser_core hawser_plot PRIVATE hawser_warnings)
find_package(PkgConfig QUIET)
if(PKG_CONFIG_FOUND)
    pkg_check_modules(LIBEDIT QUIET IMPORTED_TARGET libedit)
endif()
if(LIBEDIT_FOUND)
    target_link_libraries(hawser_mais PRIVATE PkgConfig::LIBEDIT)
    # Only the line editor's source sees libedit, so the others keep the library's flags (and
    # its precompiled header).
    set_source_files_properties(${PROJECT_SOURCE_DIR}/src/hawser/mais/line_editor.cpp
                                PROPERTIES COMPILE_DEFINITIONS HAWSER_HAVE_LIBEDIT=1
                                           SKIP_UNITY_BUILD_INCLUSION ON
                                           SKIP_PRECOMPILE_HEADERS ON)
else()
    message(STATUS "libedit not found (libedit-dev): the MAIS terminal has no line editing")
endif()
hawser_precompile_headers(hawser_mais REUSE_FROM hawser_core)
hawser_unity_build(hawser_mais)

if(NOT HAWSER_BUILD_FUZZ)
    # The command line's code as a library, so that the unit tests reach its option parsers.
    file(GLOB hawser_cli_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/hawser/cli/*.cpp)
    list(FILTER hawser_cli_sources EXCLUDE REGEX "/src/hawser/cli/main\\.cpp$")
    add_library(hawser_cli STATIC ${hawser_cli_sources})
    target_link_libraries(hawser_cli PUBLIC hawser_core hawser_plot CLI11::CLI11
                               PRIVATE hawser_warnings)
    if(HAWSER_MPI)
        # The MPI runner of `hawser lts`, a library of its own so that MPI's headers and flags
        # reach no other source; `hawser lts` initialises MPI only under an MPI launcher.
        add_library(hawser_lts_mpi STATIC ${PROJECT_SOURCE_DIR}/src/hawser/lts/mpi_runner.cpp)
        target_link_libraries(hawser_lts_mpi PUBLIC hawser_core PRIVATE MPI::MPI_C hawser_warnings)
        # The C interface from C++: without the deprecated C++ bindings <mpi.h> would pull in.
        target_compile_definitions(hawser_lts_mpi PRIVATE OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)
        target_link_libraries(hawser_cli PUBLIC hawser_lts_mpi)
        target_compile_definitions(hawser_cli PRIVATE HAWSER_HAVE_MPI=1)
    endif()
    add_executable(hawser ${PROJECT_SOURCE_DIR}/src/hawser/cli/main.cpp)
    target_link_libraries(hawser PRIVATE hawser_cli hawser_mais hawser_warnings)
    # The library's precompiled header, not one of its own: CLI11's cost in each source is the
    # code it makes, not its parsing, and a header of the command line's own would be one more
    # serial step before its sources (docs/performance.md, "Build time").
    hawser_precompile_headers(hawser_cli REUSE_FROM hawser_core)
    hawser_unity_build(hawser_cli)
endif()

if(HAWSER_PYTHON)
    add_subdirectory(src/hawser/python)
endif()

if(HAWSER_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
endif()
if(HAWSER_BUILD_FUZZ)
    add_subdirectory(tests/fuzz)
endif()
if(HAWSER_BUILD_BENCH)
    add_subdirectory(bench)
endif()
