# Stability tests: the numerical hard cases (near plane, w → 0, huge and
# non-finite inputs, guard band, slivers, watertightness, interpolation error,
# depth fighting, denormals, singular matrices, metamorphic relations) against
# the reference rasterizer of tests/support/ReferenceRasterizer.h.
add_executable(stability_tests
  StabilityHelpers.h
  NearPlaneTest.cpp
  NonFiniteTest.cpp
  GuardBandTest.cpp
  WatertightTest.cpp
  InterpolationTest.cpp
  DepthFightTest.cpp
  MetamorphicTest.cpp
  EngineErrorsTest.cpp
)
target_link_libraries(stability_tests PRIVATE tessera::rasterizer tessera::engine tessera_test_reference
  tessera_test_main)
tessera_set_warnings(stability_tests)
catch_discover_tests(stability_tests TEST_PREFIX "stability: ")
