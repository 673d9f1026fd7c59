# The Python module (docs/python.md): `import charcoal`, a long-lived charcoal.Renderer doing what the
# command line does, arrays in and out. Built for one interpreter, Debian's /usr/bin/python3 unless
# CHARCOAL_PYTHON names another: its numpy, pytest and pybind11 are Debian's packages
# (scripts/install-deps.sh). The package is assembled in the build tree (build/python/charcoal: the
# extension beside the pure-Python files), so tests and scripts import it from there with
# PYTHONPATH=build/python; `cmake --install build --component python` copies it into the interpreter's
# dist-packages under the prefix.
if(NOT pybind11_FOUND)
    message(FATAL_ERROR "CHARCOAL_BUILD_PYTHON needs pybind11 for ${CHARCOAL_PYTHON} (Debian: pybind11-dev, python3-dev)")
endif()

set(CHARCOAL_PYTHON_PACKAGE_DIR ${CMAKE_BINARY_DIR}/python/charcoal)
# NO_EXTRAS: no link-time optimisation (the archives it links are built without it; it would only slow
# the link) and no stripping.
pybind11_add_module(charcoal_python MODULE NO_EXTRAS module.cpp gbuffer_arrays.cpp renderer.cpp)
# -O1: the bindings are glue (the work is in the libraries, built -O3); at -O1 pybind11's templates take
# 18 % less compile time (20.3 -> 16.6 s of CPU for the three files), for test.sh's clean build.
target_compile_options(charcoal_python PRIVATE -O1)
target_include_directories(charcoal_python PRIVATE ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/include)
target_link_libraries(charcoal_python PRIVATE charcoal_commands charcoal_settings)
set_target_properties(charcoal_python PROPERTIES OUTPUT_NAME _charcoal
    LIBRARY_OUTPUT_DIRECTORY ${CHARCOAL_PYTHON_PACKAGE_DIR})

# The pure-Python part, copied beside the extension whenever it changes.
set(charcoal_python_sources __init__.py _params.py testing.py pytest_plugin.py)
set(copied)
foreach(file ${charcoal_python_sources})
    add_custom_command(OUTPUT ${CHARCOAL_PYTHON_PACKAGE_DIR}/${file}
        COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/charcoal/${file}
                ${CHARCOAL_PYTHON_PACKAGE_DIR}/${file}
        DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/charcoal/${file})
    list(APPEND copied ${CHARCOAL_PYTHON_PACKAGE_DIR}/${file})
endforeach()
add_custom_target(charcoal_python_sources ALL DEPENDS ${copied})
add_dependencies(charcoal_python charcoal_python_sources)

if(CHARCOAL_INSTALL)
    # Debian's layout under the prefix (/usr/local/lib/python3.11/dist-packages, on /usr/bin/python3's path);
    # a virtual environment installs with pip instead (docs/python.md).
    set(CHARCOAL_PYTHON_INSTALL_DIR
        "${CMAKE_INSTALL_LIBDIR}/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
        CACHE STRING "Where `cmake --install --component python` puts the charcoal package (relative: to the prefix)")
    install(TARGETS charcoal_python LIBRARY DESTINATION ${CHARCOAL_PYTHON_INSTALL_DIR}/charcoal
        COMPONENT python EXCLUDE_FROM_ALL)
    install(FILES ${copied} DESTINATION ${CHARCOAL_PYTHON_INSTALL_DIR}/charcoal COMPONENT python
        EXCLUDE_FROM_ALL)
endif()
