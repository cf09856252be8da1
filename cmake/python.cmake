# The Python module (HAWSER_PYTHON): found before any target is defined, because the module links
# the static library into a shared object, which needs the whole build position independent.

# The interpreter: the first python3 on the PATH that imports NumPy (a version manager's shim may
# come first without it, and the module's tests need NumPy). Python3_EXECUTABLE overrides.
if(NOT DEFINED Python3_EXECUTABLE AND NOT DEFINED CACHE{Python3_EXECUTABLE})
    string(REPLACE ":" ";" hawser_path_dirs "$ENV{PATH}")
    foreach(dir IN LISTS hawser_path_dirs)
        if(EXISTS "${dir}/python3")
            execute_process(COMMAND "${dir}/python3" -c "import numpy"
                            RESULT_VARIABLE hawser_numpy_missing OUTPUT_QUIET ERROR_QUIET)
            if(hawser_numpy_missing EQUAL 0)
                set(Python3_EXECUTABLE "${dir}/python3" CACHE FILEPATH "Python of the module")
                break()
            endif()
        endif()
    endforeach()
endif()
find_package(Python3 3.9 QUIET COMPONENTS Interpreter Development.Module)
if(Python3_FOUND)
    find_package(pybind11 2.6 CONFIG QUIET)
endif()
set(hawser_python_default OFF)
# Not in the fuzz and sanitizer builds: their instrumented library would need the sanitizers'
# runtime preloaded into the interpreter.
if(Python3_FOUND AND pybind11_FOUND AND NOT HAWSER_BUILD_FUZZ AND NOT HAWSER_SANITIZE)
    set(hawser_python_default ON)
endif()
option(HAWSER_PYTHON "Build the Python module (needs Python 3 development files and pybind11)"
       ${hawser_python_default})
if(HAWSER_PYTHON)
    if(NOT (Python3_FOUND AND pybind11_FOUND))
        message(FATAL_ERROR "HAWSER_PYTHON needs Python 3 (Development.Module) and pybind11")
    endif()
    set(CMAKE_POSITION_INDEPENDENT_CODE ON)
    message(STATUS "hawser: Python module for ${Python3_EXECUTABLE} (${Python3_VERSION})")
endif()
