# The Python module: `import elbench` with build/python on PYTHONPATH
# (pybind11, Debian pybind11-dev; the system python3 with numpy).
find_package(pybind11 2.10 CONFIG REQUIRED)
pybind11_add_module(_elbench elbench_module.cpp python_controller.cpp plant_bindings.cpp)
target_link_libraries(_elbench PRIVATE elbench::core elbench_warnings)
set_target_properties(_elbench PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/elbench)
configure_file(elbench/__init__.py ${CMAKE_CURRENT_BINARY_DIR}/elbench/__init__.py COPYONLY)
