# The Python module `reactgan` (pybind11, Debian's pybind11-dev), over the pipeline and the
# Eigen runtime: build/python/reactgan.cpython-*.so with its type stubs, importable with
# PYTHONPATH=build/python; `cmake --install` puts it in PREFIX/lib/python3/dist-packages.
# Blender runs on the system's Python: build for that one unless told otherwise
# (-DPython_EXECUTABLE=...), not for a pyenv or venv python that comes first on PATH.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")
endif()
find_package(Python 3 REQUIRED COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 CONFIG REQUIRED)

# The static libraries inside a Python extension must be position-independent.
set_target_properties(reactgan_core reactgan_datasets reactgan_runtime reactgan_retarget
                      reactgan_exporters reactgan_pipeline PROPERTIES POSITION_INDEPENDENT_CODE ON)
# NO_EXTRAS: no link-time optimisation (its serial link warns, and gains nothing here).
pybind11_add_module(reactgan_python MODULE NO_EXTRAS module.cpp arrays.cpp file_binding.cpp model_binding.cpp
                    rig_binding.cpp)
set(REACTGAN_PYTHON_DIR ${CMAKE_BINARY_DIR}/python)
set_target_properties(reactgan_python PROPERTIES OUTPUT_NAME reactgan
                      LIBRARY_OUTPUT_DIRECTORY ${REACTGAN_PYTHON_DIR})
target_compile_definitions(reactgan_python PRIVATE REACTGAN_VERSION="${PROJECT_VERSION}")
# OpenBLAS and tinygltf first in the search order, as for the CLI (see the top CMakeLists).
target_link_libraries(reactgan_python PRIVATE reactgan_blas reactgan_gltf_first reactgan_pipeline
                                              reactgan_warnings ${CMAKE_DL_LIBS})
# The stubs beside the module, so editors and type checkers see the signatures.
add_custom_command(TARGET reactgan_python POST_BUILD
                   COMMAND ${CMAKE_COMMAND} -E copy_if_different
                           ${CMAKE_CURRENT_SOURCE_DIR}/reactgan.pyi ${REACTGAN_PYTHON_DIR}/reactgan.pyi)
set(REACTGAN_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING
    "Where cmake --install puts the Python module, under the prefix")
install(TARGETS reactgan_python LIBRARY DESTINATION ${REACTGAN_PYTHON_INSTALL_DIR})
install(FILES reactgan.pyi DESTINATION ${REACTGAN_PYTHON_INSTALL_DIR})
