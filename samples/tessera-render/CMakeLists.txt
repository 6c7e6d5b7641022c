# tessera-render: renders a glTF/GLB file to an image (see main.cpp for usage).
add_executable(tessera-render main.cpp)
target_link_libraries(tessera-render PRIVATE tessera::loaders)
tessera_set_warnings(tessera-render)
