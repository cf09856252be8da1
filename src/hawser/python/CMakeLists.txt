# The `hawser` Python module: a front end over analysis/ (docs/user/python.md). Built into
# <build>/python, which is what PYTHONPATH names to import it from the build tree.
pybind11_add_module(hawser_python MODULE module.cpp errors.cpp case.cpp lines.cpp statics.cpp dynamics.cpp
                    lts.cpp assess.cpp optimise.cpp line_dynamics.cpp environment.cpp
                    distances.cpp convert.cpp)
set_target_properties(hawser_python PROPERTIES
    OUTPUT_NAME hawser
    LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python
    UNITY_BUILD OFF)
target_link_libraries(hawser_python PRIVATE hawser_core hawser_warnings)
# The interpreter the module is built for, beside it: scripts/run-example.sh runs the Python
# example with it (the first python3 on the PATH may be another one).
file(WRITE ${PROJECT_BINARY_DIR}/python/interpreter "${Python3_EXECUTABLE}\n")
