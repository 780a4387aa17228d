# The Python package: build/python/takt/ (__init__.py and the pure-Python modules over the compiled
# extension takt/_takt.*.so, and bin/takt, the command its sweeps run), used as
# `PYTHONPATH=build/python python3 -c "import takt"`.
# NO_EXTRAS: no link-time optimization, which only slowed the link (the library itself is not LTO-built).
pybind11_add_module(takt_python NO_EXTRAS takt_module.cpp move_bindings.cpp cell_bindings.cpp any_state_bindings.cpp
  sweep_bindings.cpp)
set(takt_package ${PROJECT_BINARY_DIR}/python/takt)
set_target_properties(takt_python PROPERTIES OUTPUT_NAME _takt LIBRARY_OUTPUT_DIRECTORY ${takt_package})
target_compile_options(takt_python PRIVATE ${TAKT_WARNINGS} ${TAKT_WIRING_OPTIMIZATION})
target_link_libraries(takt_python PRIVATE takt nlohmann_json::nlohmann_json)
set(takt_package_modules __init__.py sweep.py)
foreach(module ${takt_package_modules})
  configure_file(takt/${module} ${takt_package}/${module} COPYONLY)
endforeach()
# The package's own takt command, linked to the build's: a sweep's workers run their cases with it.
add_dependencies(takt_python takt_cli)
add_custom_command(TARGET takt_python POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E make_directory ${takt_package}/bin
  COMMAND ${CMAKE_COMMAND} -E create_symlink $<TARGET_FILE:takt_cli> ${takt_package}/bin/takt)
# Debian's layout: PREFIX/lib/python3/dist-packages is on python3's path for PREFIX = /usr and /usr/local;
# installed, the package finds takt on PATH.
install(TARGETS takt_python LIBRARY DESTINATION lib/python3/dist-packages/takt)
foreach(module ${takt_package_modules})
  install(FILES takt/${module} DESTINATION lib/python3/dist-packages/takt)
endforeach()
