# The Python module: build/python/takt.*.so, used as `PYTHONPATH=build/python python3 -c "import takt"`.
# NO_EXTRAS: no link-time optimization, which only slowed the link (the library itself is not LTO-built).
pybind11_add_module(takt_python NO_EXTRAS takt_module.cpp move_bindings.cpp cell_bindings.cpp any_state_bindings.cpp)
set_target_properties(takt_python PROPERTIES OUTPUT_NAME takt LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
target_compile_options(takt_python PRIVATE ${TAKT_WARNINGS} ${TAKT_WIRING_OPTIMIZATION})
target_link_libraries(takt_python PRIVATE takt nlohmann_json::nlohmann_json)
# Debian's layout: PREFIX/lib/python3/dist-packages is on python3's path for PREFIX = /usr and /usr/local.
install(TARGETS takt_python LIBRARY DESTINATION lib/python3/dist-packages)
