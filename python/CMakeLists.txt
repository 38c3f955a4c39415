# The Python module `greenpack`: a package folder build/python/greenpack/ holding __init__.py and
# the pybind11 extension _greenpack, so that PYTHONPATH=build/python makes `import greenpack`
# work from the build tree; `cmake --install` puts the same folder in GREENPACK_PYTHON_DIR.
pybind11_add_module(_greenpack
  module.cpp
  bindings.cpp
  dicts.cpp
  packing.cpp
  response.cpp
  analysis.cpp
  run.cpp
  results.cpp
)
target_link_libraries(_greenpack PRIVATE greenpack_pipeline)
set(greenpack_package_dir ${PROJECT_BINARY_DIR}/python/greenpack)
set_target_properties(_greenpack PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${greenpack_package_dir})
configure_file(greenpack/__init__.py ${greenpack_package_dir}/__init__.py COPYONLY)

set(GREENPACK_PYTHON_DIR "lib/python3/dist-packages/greenpack" CACHE STRING
    "Install folder of the Python package, relative to CMAKE_INSTALL_PREFIX (Debian's site folder for /usr/local)")
install(TARGETS _greenpack LIBRARY DESTINATION ${GREENPACK_PYTHON_DIR})
install(FILES greenpack/__init__.py DESTINATION ${GREENPACK_PYTHON_DIR})
