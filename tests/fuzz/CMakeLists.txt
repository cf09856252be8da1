# libFuzzer targets, one per reader: tests/fuzz/<reader>/fuzz_<reader>.cpp, seeded by
# tests/fuzz/<reader>/corpus/ (run by scripts/run-fuzz.sh).
file(GLOB fuzz_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${fuzz_dirs})
    if(IS_DIRECTORY ${dir})
        get_filename_component(reader ${dir} NAME)
        if(EXISTS ${dir}/fuzz_${reader}.cpp)
            add_executable(fuzz_${reader} ${dir}/fuzz_${reader}.cpp)
            target_link_libraries(fuzz_${reader} PRIVATE hawser_core)
            target_link_options(fuzz_${reader} PRIVATE -fsanitize=fuzzer)
        endif()
    endif()
endforeach()
