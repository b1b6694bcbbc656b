# The rotorsim Python package (docs/python.md): the pybind11 extension rotorsim._rotorsim over the public C++
# API, and the pure-Python modules of python/rotorsim (results as pandas DataFrames, plots, sweeps).
#   In the build tree: build/python/rotorsim/ holds both, importable with PYTHONPATH=build/python.
#   `pip install .` (scikit-build-core, pyproject.toml): the same extension, installed with the package.
# Python: Debian's /usr/bin/python3 (its numpy 1.24 matches Debian's pybind11 2.10) unless
# Python_EXECUTABLE says otherwise; scikit-build-core passes the interpreter that runs pip.
if(NOT DEFINED Python_EXECUTABLE AND NOT SKBUILD AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 CONFIG REQUIRED)

pybind11_add_module(_rotorsim src/rotorsim_module.cpp)
target_link_libraries(_rotorsim PRIVATE rotorsim_lib)
set(ROTORSIM_PY_PACKAGE_DIR ${PROJECT_BINARY_DIR}/python/rotorsim)
set_target_properties(_rotorsim PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${ROTORSIM_PY_PACKAGE_DIR})

# The package's Python sources, copied next to the extension at build time (a change is picked up by the
# next build).
file(GLOB ROTORSIM_PY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/rotorsim/*.py
  ${CMAKE_CURRENT_SOURCE_DIR}/rotorsim/*.pyi ${CMAKE_CURRENT_SOURCE_DIR}/rotorsim/py.typed)
set(ROTORSIM_PY_COPIES)
foreach(src IN LISTS ROTORSIM_PY_SOURCES)
  get_filename_component(name ${src} NAME)
  add_custom_command(OUTPUT ${ROTORSIM_PY_PACKAGE_DIR}/${name}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${src} ${ROTORSIM_PY_PACKAGE_DIR}/${name}
    DEPENDS ${src} VERBATIM)
  list(APPEND ROTORSIM_PY_COPIES ${ROTORSIM_PY_PACKAGE_DIR}/${name})
endforeach()
add_custom_target(rotorsim_python_sources ALL DEPENDS ${ROTORSIM_PY_COPIES})
add_dependencies(_rotorsim rotorsim_python_sources)

# The CLI's `plot` and `sweep` run `python -m rotorsim` with this interpreter and the build tree's package.
target_compile_definitions(rotorsim PRIVATE ROTORSIM_PYTHON_EXECUTABLE="${Python_EXECUTABLE}"
  ROTORSIM_PYTHON_DIR="${PROJECT_BINARY_DIR}/python")
set(ROTORSIM_PYTHON_EXECUTABLE ${Python_EXECUTABLE} PARENT_SCOPE)

if(SKBUILD)
  install(TARGETS _rotorsim LIBRARY DESTINATION rotorsim COMPONENT python)
  install(FILES ${ROTORSIM_PY_SOURCES} DESTINATION rotorsim COMPONENT python)
endif()
