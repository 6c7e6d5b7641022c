# tessera-make-assets: the procedural sample-scene generator. Its output is committed
# under assets/scenes/; regenerate with
#   build/release/assets/tessera-make-assets assets/scenes
find_package(nlohmann_json 3 REQUIRED)

add_executable(tessera-make-assets generator/MakeSampleScenes.cpp)
target_compile_features(tessera-make-assets PRIVATE cxx_std_20)
target_link_libraries(tessera-make-assets PRIVATE nlohmann_json::nlohmann_json OpenImageIO::OpenImageIO)
tessera_set_warnings(tessera-make-assets)
