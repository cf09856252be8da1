find_package(benchmark REQUIRED)
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
if(bench_sources)
    add_executable(hawser_bench ${bench_sources})
    target_link_libraries(hawser_bench PRIVATE hawser_core hawser_warnings TBB::tbb
                                               benchmark::benchmark_main)
    # The positioning benchmark reads the shipped example; the SAM one times the tests' line.
    target_compile_definitions(hawser_bench PRIVATE HAWSER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    target_include_directories(hawser_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
endif()
