# strm's Python module (docs/python.md): the package strm (strm/__init__.py) around the extension
# strm._strm (strm_module.cpp), laid out in the build tree as BUILD/python/strm/ (so
# PYTHONPATH=BUILD/python imports it) and installed to PREFIX/${STRM_PYTHON_INSTALL_DIR}/strm.
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 CONFIG QUIET)
strm_require(pybind11_FOUND "pybind11" "pybind11-dev python3-pybind11")

set(STRM_PYTHON_DIR ${PROJECT_BINARY_DIR}/python/strm)
pybind11_add_module(strm_python MODULE ${CMAKE_CURRENT_SOURCE_DIR}/strm_module.cpp)
target_link_libraries(strm_python PRIVATE strm_experiments)
set_target_properties(strm_python PROPERTIES OUTPUT_NAME _strm LIBRARY_OUTPUT_DIRECTORY
                                             ${STRM_PYTHON_DIR})
# The pure-Python part is copied beside the extension at every build.
file(GLOB STRM_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/strm/*.py)
set(_copied "")
foreach(src ${STRM_PYTHON_SOURCES})
  get_filename_component(name ${src} NAME)
  add_custom_command(OUTPUT ${STRM_PYTHON_DIR}/${name}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${src} ${STRM_PYTHON_DIR}/${name}
                     DEPENDS ${src})
  list(APPEND _copied ${STRM_PYTHON_DIR}/${name})
endforeach()
add_custom_target(strm_python_files ALL DEPENDS ${_copied})
add_dependencies(strm_python strm_python_files)

set(STRM_PYTHON_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/python3/dist-packages" CACHE STRING
    "Where cmake --install puts the strm package, under the prefix")
install(TARGETS strm_python LIBRARY DESTINATION ${STRM_PYTHON_INSTALL_DIR}/strm)
install(FILES ${STRM_PYTHON_SOURCES} DESTINATION ${STRM_PYTHON_INSTALL_DIR}/strm)
