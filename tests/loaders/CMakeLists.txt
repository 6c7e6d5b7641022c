# Loader tests: the glTF importer on the corpus and on small hand-written files
# (data/), its error messages, and the tessera-render command line.
add_executable(loaders_tests
  GltfImporterTest.cpp
  GltfErrorsTest.cpp
  CliTest.cpp
  GltfCorpusTest.cpp
  GltfSkinTest.cpp
  GltfMorphTest.cpp
  GltfAnimationTest.cpp
  AnimationCliTest.cpp
  GltfDracoTest.cpp
  GltfMeshoptTest.cpp
  GltfInstancingTest.cpp
  GltfPrimitiveModesTest.cpp
  GltfM3gTest.cpp
  GltfM3gErrorsTest.cpp
  GltfAnimationPointerTest.cpp
  GltfExtrasTest.cpp
  GltfHostileTest.cpp
  GltfExportTest.cpp
  GltfExportAnimationTest.cpp
  GltfRoundTripTest.cpp
)
# meshoptimizer's encoder builds the EXT_meshopt_compression test files.
find_package(meshoptimizer REQUIRED CONFIG)
target_link_libraries(loaders_tests PRIVATE tessera::loaders tessera_test_main tessera_test_support
  meshoptimizer::meshoptimizer)
target_compile_definitions(loaders_tests PRIVATE
  TESSERA_GLTF_CORPUS_DIR="${TESSERA_GLTF_CORPUS_DIR}"
  TESSERA_LOADERS_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  TESSERA_LOADERS_TEST_OUTPUT="${CMAKE_CURRENT_BINARY_DIR}/output")
if(TARGET tessera-render)
  add_dependencies(loaders_tests tessera-render)
  target_compile_definitions(loaders_tests PRIVATE TESSERA_RENDER_EXE="$<TARGET_FILE:tessera-render>")
endif()
tessera_set_warnings(loaders_tests)
catch_discover_tests(loaders_tests TEST_PREFIX "loaders: "
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  PROPERTIES ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp")
