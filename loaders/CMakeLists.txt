# tessera_loaders: glTF 2.0 through tinygltf (Debian's shared library), images
# through OpenImageIO. The only library that links either (Debian's OpenImageIO
# package needs cmake/TesseraFixOpenImageIO.cmake, applied at the top level).

add_library(tessera_loaders
  src/ImportError.cpp
  src/Diagnostics.cpp
  src/image/OiioImageIO.cpp
  src/image/PngIccStrip.cpp
  src/gltf/GltfImporter.cpp
  src/gltf/GltfParse.cpp
  src/gltf/GltfValidate.cpp
  src/gltf/GltfExtensions.cpp
  src/gltf/GltfDataChecks.cpp
  src/gltf/SkinAnimationDataChecks.cpp
  src/gltf/GltfSchemaChecks.cpp
  src/gltf/AccessorReader.cpp
  src/gltf/SceneBuilder.cpp
  src/gltf/MaterialMapping.cpp
  src/gltf/UriResolver.cpp
  src/gltf/SkinBuilder.cpp
  src/gltf/MorphBuilder.cpp
  src/gltf/AnimationBuilder.cpp
  src/gltf/DracoDecoder.cpp
  src/gltf/MeshoptDecoder.cpp
  src/gltf/Instancing.cpp
  src/gltf/LinePrimitives.cpp
  src/gltf/TinyGltfInput.cpp
  src/gltf/M3gExtension.cpp
  src/gltf/M3gMaterial.cpp
  src/gltf/M3gScene.cpp
  src/gltf/ImageFormat.cpp
  src/gltf/NodeVisibility.cpp
  src/gltf/AnimationPointer.cpp
  src/gltf/StoredPose.cpp
  src/gltf/Extras.cpp
  src/gltf/JsonDepth.cpp
  src/gltf/export/GltfExporter.cpp
  src/gltf/export/ExportState.cpp
  src/gltf/export/BufferWriter.cpp
  src/gltf/export/NodeWriter.cpp
  src/gltf/export/AnimationWriter.cpp
  src/gltf/export/MeshWriter.cpp
  src/gltf/export/MaterialWriter.cpp
  src/gltf/export/CameraLightWriter.cpp
  src/gltf/export/M3gExtensionWriter.cpp
  src/gltf/export/GltfFileWriter.cpp
)
add_library(tessera::loaders ALIAS tessera_loaders)
# Compressed mesh data (KHR_draco_mesh_compression, EXT_meshopt_compression):
# Debian's libdraco-dev and libmeshoptimizer-dev ship CMake configs. Private:
# no loader header names their types.
find_package(draco REQUIRED CONFIG)
find_package(meshoptimizer REQUIRED CONFIG)
target_include_directories(tessera_loaders
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE src)
target_link_libraries(tessera_loaders PUBLIC tessera_engine
  PRIVATE TinyGLTF::TinyGLTF OpenImageIO::OpenImageIO draco::draco meshoptimizer::meshoptimizer)
# nlohmann::json (header-only, /usr/include) is used for the validation pass.
set_target_properties(tessera_loaders PROPERTIES EXPORT_NAME loaders)
tessera_set_warnings(tessera_loaders)
