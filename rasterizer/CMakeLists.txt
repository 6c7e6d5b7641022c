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
  src/fragment/simd/Chain.cpp
  src/fragment/simd/ChainShade.cpp
  src/fragment/simd/ChainSample.cpp
  src/fragment/simd/ChainWrite.cpp
  src/format/DepthStencil.cpp
  src/format/Resolve.cpp
  src/primitive/PointLineSetup.cpp
)
add_library(tessera::rasterizer ALIAS tessera_rasterizer)
target_include_directories(tessera_rasterizer
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE src)
# Highway (libhwy-dev): the SIMD fragment chains, one source for AVX-512, AVX2,
# SSE4 and a portable fallback, picked at run time (fragment/simd/Chain.h).
# SSSE3 is left out: SSE4 covers every x86-64 machine it would serve bar the oldest.
find_package(hwy REQUIRED CONFIG)
target_link_libraries(tessera_rasterizer PRIVATE Threads::Threads hwy::hwy)
target_compile_definitions(tessera_rasterizer PRIVATE "HWY_DISABLED_TARGETS=HWY_SSSE3")
# No fused multiply-add contraction anywhere in the rasterizer: the SIMD chains
# are bit-identical to the scalar generic program only if neither side fuses
# (GCC contracts a·b + c by default wherever the target has FMA).
target_compile_options(tessera_rasterizer PRIVATE -ffp-contract=off)
set_target_properties(tessera_rasterizer PROPERTIES EXPORT_NAME rasterizer)
tessera_set_warnings(tessera_rasterizer)
