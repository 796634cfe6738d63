# The `auvtune` Python module: one extension module, importable from build/python and
# installed into <prefix>/${AUVTUNE_PYTHON_INSTALL_DIR} (docs/python.md).
pybind11_add_module(auvtune_python MODULE NO_EXTRAS
  module.cpp python_problem.cpp python_run.cpp)
target_link_libraries(auvtune_python PRIVATE auvtune_experiments)
add_dependencies(auvtune_python auvtune_pagmo)  # loaded from beside build/python (tuners/pagmo_plugin.hpp)
target_compile_definitions(auvtune_python PRIVATE AUVTUNE_VERSION="${PROJECT_VERSION}")
set_target_properties(auvtune_python PROPERTIES
  OUTPUT_NAME auvtune
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
install(TARGETS auvtune_python LIBRARY DESTINATION ${AUVTUNE_PYTHON_INSTALL_DIR})
