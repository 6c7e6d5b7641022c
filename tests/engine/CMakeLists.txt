# Engine tests: the M3G object model and the frame compiler, without pixels
# (private headers of engine/src are visible so the compiler's parts can be
# tested one by one).
add_executable(engine_tests
  TransformableTest.cpp
  GroupTest.cpp
  CameraTest.cpp
  VertexDataTest.cpp
  SortKeyTest.cpp
  AppearanceCompilerTest.cpp
  ErrorMessagesTest.cpp
  FogFactorTest.cpp
  ErrorOf.h
  VectorChecks.h
  TransformTest.cpp
  AlignmentTest.cpp
  PickTest.cpp
  KeyframeSequenceTest.cpp
  AnimationTest.cpp
  MorphingTest.cpp
  SkinningTest.cpp
  SpriteGeometryTest.cpp
  DuplicateTest.cpp
  CubicSplineTest.cpp
  UserObjectTest.cpp
)
target_link_libraries(engine_tests PRIVATE tessera::engine tessera_test_main)
target_include_directories(engine_tests PRIVATE ${PROJECT_SOURCE_DIR}/engine/src)
tessera_set_warnings(engine_tests)
catch_discover_tests(engine_tests TEST_PREFIX "engine: ")
