# Tests: Catch2 v2 executables, one per layer, registered with CTest. Test names
# carry the layer as prefix ("rasterizer: …") so `ctest -R rasterizer` runs one.
find_package(Catch2 2 REQUIRED)
include(Catch)

# The Catch2 main, compiled once.
add_library(tessera_test_main STATIC support/CatchMain.cpp)
target_link_libraries(tessera_test_main PUBLIC Catch2::Catch2)

# Golden-image comparison (OpenImageIO for PNG I/O, as STYLE.md §1 allows).
add_library(tessera_test_support STATIC support/ImageCompare.cpp)
target_include_directories(tessera_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tessera_test_support PUBLIC tessera::engine PRIVATE OpenImageIO::OpenImageIO)
target_compile_definitions(tessera_test_support PUBLIC
  TESSERA_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
  TESSERA_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output")
tessera_set_warnings(tessera_test_support)

# The references written from the definitions: the int64/double rasterizer and
# the double-precision lighting equation, with the seeded random inputs the
# lighting tests feed it (public rasterizer headers only).
add_library(tessera_test_reference STATIC support/ReferenceRasterizer.cpp
  support/LightingReference.cpp support/RandomLighting.cpp)
target_include_directories(tessera_test_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tessera_test_reference PUBLIC tessera::rasterizer)
tessera_set_warnings(tessera_test_reference)

add_subdirectory(rasterizer)
add_subdirectory(engine)
add_subdirectory(loaders)
add_subdirectory(render)
add_subdirectory(install)
add_subdirectory(stability)
if(TESSERA_MESA_REFERENCE)
  add_subdirectory(mesa)
endif()
if(TESSERA_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
