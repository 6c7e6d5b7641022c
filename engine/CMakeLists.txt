# tessera_engine: the M3G object model (one .cpp per class under src/scene) and
# the frame compiler that turns a World into rasterizer draw calls (src/render).
add_library(tessera_engine
  src/detail/Error.cpp
  src/scene/Object3D.cpp
  src/scene/Transformable.cpp
  src/scene/Node.cpp
  src/scene/NodeAlignment.cpp
  src/scene/Group.cpp
  src/scene/World.cpp
  src/scene/Camera.cpp
  src/scene/Light.cpp
  src/scene/Background.cpp
  src/scene/Image2D.cpp
  src/scene/VertexArray.cpp
  src/scene/VertexBuffer.cpp
  src/scene/IndexBuffer.cpp
  src/scene/TriangleStripArray.cpp
  src/scene/Material.cpp
  src/scene/CompositingMode.cpp
  src/scene/Fog.cpp
  src/scene/Texture.cpp
  src/scene/Texture2D.cpp
  src/scene/TextureCube.cpp
  src/scene/TextureCombiner.cpp
  src/scene/Appearance.cpp
  src/scene/Mesh.cpp
  src/scene/Transform.cpp
  src/scene/Blender.cpp
  src/scene/Stencil.cpp
  src/scene/RayIntersection.cpp
  src/scene/KeyframeSequence.cpp
  src/scene/AnimationController.cpp
  src/scene/AnimationTrack.cpp
  src/animation/Interpolation.cpp
  src/animation/AnimationTarget.cpp
  src/scene/MorphingMesh.cpp
  src/scene/SkinnedMesh.cpp
  src/scene/Sprite3D.cpp
  src/render/Graphics3D.cpp
  src/render/RenderQueue.cpp
  src/render/LightCollector.cpp
  src/render/AppearanceCompiler.cpp
  src/render/GeometryCache.cpp
  src/render/Frustum.cpp
  src/render/FramePlanes.cpp
  src/render/PlaneTraffic.cpp
  src/pick/GroupPick.cpp
  src/pick/Picker.cpp
  src/pick/PickPositions.cpp
  src/pick/RayTriangle.cpp
  src/render/Deformer.cpp
  src/render/SpriteGeometry.cpp
  src/render/ProjectorMatrix.cpp
  src/render/BumpColors.cpp
  src/render/RenderedCubes.cpp
)
add_library(tessera::engine ALIAS tessera_engine)
target_include_directories(tessera_engine
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE src)
# GLM is part of the engine's API; the rasterizer's headers appear in a few
# engine headers (limits), so it is public too.
target_link_libraries(tessera_engine PUBLIC tessera_rasterizer glm::glm)
set_target_properties(tessera_engine PROPERTIES EXPORT_NAME engine)
tessera_set_warnings(tessera_engine)
# Picking's edge functions must be exact negations across a shared edge; an FMA
# would break that (see src/pick/RayTriangle.h).
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set_source_files_properties(src/pick/RayTriangle.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
endif()
