# Render tests: whole scenes through every layer (loader → engine → rasterizer),
# compared with goldens in tests/golden/ (256×256).
add_executable(render_tests SceneRenderTest.cpp BackgroundTest.cpp LightScopeTest.cpp FrameCompilerTest.cpp
  Graphics3DModesTest.cpp DeformedAndSpriteTest.cpp EngineTexturingTest.cpp PointsLinesTest.cpp
  ProjectorTest.cpp BumpLightTest.cpp RenderedCubeTest.cpp AlphaFuncMaskTest.cpp
  SceneBuilders.h)
target_link_libraries(render_tests PRIVATE tessera::loaders tessera_test_support tessera_test_main)
target_compile_definitions(render_tests PRIVATE
  TESSERA_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets"
  TESSERA_GLTF_CORPUS_DIR="${TESSERA_GLTF_CORPUS_DIR}")
tessera_set_warnings(render_tests)
catch_discover_tests(render_tests TEST_PREFIX "render: ")
