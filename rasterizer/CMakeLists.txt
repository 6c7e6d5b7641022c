# tessera_rasterizer: the GLES 1.1 fixed-function pipeline on 64×64 tiles.
# Depends on no third-party library (public headers use the standard library only).
add_library(tessera_rasterizer
  src/Rasterizer.cpp
  src/texture/Texture.cpp
  src/texture/Sampler.cpp
  src/vertex/VertexProcessor.cpp
  src/vertex/Lighting.cpp
  src/vertex/Clipper.cpp
  src/setup/TriangleSetup.cpp
  src/bin/Scene.cpp
  src/raster/TileExecutor.cpp
  src/raster/TileRasterizer.cpp
  src/fragment/FragmentKey.cpp
  src/fragment/ProgramCache.cpp
  src/fragment/programs/Generic.cpp
  src/fragment/programs/FastUntextured.cpp
  src/fragment/programs/FastTextured.cpp
  src/format/DepthStencil.cpp
  src/format/Resolve.cpp
  src/primitive/PointLineSetup.cpp
)
add_library(tessera::rasterizer ALIAS tessera_rasterizer)
target_include_directories(tessera_rasterizer
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE src)
target_link_libraries(tessera_rasterizer PRIVATE Threads::Threads)
set_target_properties(tessera_rasterizer PROPERTIES EXPORT_NAME rasterizer)
tessera_set_warnings(tessera_rasterizer)
