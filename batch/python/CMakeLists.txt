# privmap_python — `import privmap`: a pybind11 module over the library (docs/python.md), the
# top layer (it links the experiment and audit libraries; nothing links it). Built for
# Debian's /usr/bin/python3 into build/python/privmap/, so PYTHONPATH=build/python finds it,
# and installed into <prefix>/lib/python3/dist-packages/privmap (on Debian's sys.path for the
# prefixes /usr and /usr/local).
set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The interpreter the module is built for")
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.10 CONFIG REQUIRED)

pybind11_add_module(privmap_python
  src/module.cpp
  src/errors.cpp
  src/interruptible_call.cpp
  src/json_objects.cpp
  src/query_table.cpp
  src/stage_settings.cpp
  src/scene_roadmap.cpp
  src/labels.cpp
  src/sweep.cpp
  src/fronts.cpp
  src/audit.cpp
  src/experiment.cpp
)
target_link_libraries(privmap_python PRIVATE privmap::experiment privmap::audit)
target_compile_features(privmap_python PRIVATE cxx_std_20)
target_compile_options(privmap_python PRIVATE
  $<TARGET_PROPERTY:privmap_warnings,INTERFACE_COMPILE_OPTIONS>)

# The package: the extension beside privmap/*.py and the stubs, in build/python/privmap.
set(PRIVMAP_PYTHON_PACKAGE_DIR "${PROJECT_BINARY_DIR}/python/privmap")
set_target_properties(privmap_python PROPERTIES
  OUTPUT_NAME _privmap
  LIBRARY_OUTPUT_DIRECTORY "${PRIVMAP_PYTHON_PACKAGE_DIR}")
set(PRIVMAP_PYTHON_FILES privmap/__init__.py privmap/__init__.pyi privmap/py.typed)
foreach(file IN LISTS PRIVMAP_PYTHON_FILES)
  configure_file(${file} "${PROJECT_BINARY_DIR}/python/${file}" COPYONLY)
endforeach()

set(PRIVMAP_PYTHON_INSTALL_DIR "lib/python3/dist-packages" CACHE PATH
    "Where `cmake --install` puts the privmap package, relative to the prefix")
install(TARGETS privmap_python LIBRARY DESTINATION ${PRIVMAP_PYTHON_INSTALL_DIR}/privmap)
install(FILES ${PRIVMAP_PYTHON_FILES} DESTINATION ${PRIVMAP_PYTHON_INSTALL_DIR}/privmap)
