// The TESSERA_m3g extension (GLTF-MAPPING.md §2) as typed values: what the
// validate phase read from the raw JSON, with every field optional (absent =
// keep the default mapping, §3.1). parseM3gExtension() is the strict schema:
// every unknown field, wrong type, unknown enum name, out-of-range value or bad
// index is an ImportError Malformed naming the exact JSON path. The build phase
// (M3gMaterial.cpp, M3gScene.cpp) reads only these values, never the JSON.
#pragma once

#include "GltfContext.h"

#include <engine/Background.h>
#include <engine/Blender.h>
#include <engine/CompositingMode.h>
#include <engine/Fog.h>
#include <engine/Image2D.h>
#include <engine/Light.h>
#include <engine/PolygonMode.h>
#include <engine/Stencil.h>
#include <engine/Texture.h>
#include <engine/TextureCombiner.h>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <array>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace tessera::loaders::gltf::m3g {

inline constexpr const char* NAME = "TESSERA_m3g";

struct Lighting {
    std::optional<glm::vec3> ambient, emissive, specular;
    std::optional<glm::vec4> diffuse;
    std::optional<float> shininess;
    std::optional<bool> vertexColorTracking;
};

struct Polygon {
    std::optional<PolygonMode::Culling> culling;
    std::optional<PolygonMode::Winding> winding;
    std::optional<PolygonMode::Shading> shading;
    std::optional<bool> twoSidedLighting, localCameraLighting, perspectiveCorrection;
};

struct BlenderSpec {
    std::optional<Blender::Factor> srcColor, dstColor, srcAlpha, dstAlpha;
    std::optional<Blender::Equation> colorEquation, alphaEquation;
    std::optional<glm::vec4> constant;
};

struct StencilFace {
    std::optional<Stencil::Func> func;
    std::optional<int> ref, valueMask, writeMask;
    std::optional<Stencil::Operation> fail, depthFail, depthPass;
};

struct Compositing {
    std::optional<CompositingMode::Blending> blending;
    std::optional<BlenderSpec> blender;
    std::optional<CompositingMode::LogicOp> logicOp;
    /// alphaTest: func (default GEQUAL) and ref (default 0); GEQUAL becomes M3G's
    /// threshold, any other function CompositingMode::setAlphaTest().
    std::optional<std::pair<CompositingMode::CompareFunc, float>> alphaTest;
    std::optional<bool> depthTest, depthWrite;
    std::optional<CompositingMode::DepthFunc> depthFunc;
    std::optional<glm::vec2> depthOffset; ///< factor, units
    std::optional<std::array<bool, 4>> colorWriteMask; ///< R, G, B, A
    std::optional<StencilFace> stencilFront, stencilBack;
    bool stencil = false; ///< a `stencil` object is present (possibly empty)
    std::optional<std::array<int, 4>> scissor;
};

struct CombineChannel {
    std::optional<TextureCombiner::Function> function;
    std::vector<TextureCombiner::Source> sources;   ///< 0…3 leading entries
    std::vector<TextureCombiner::Operand> operands; ///< 0…3 leading entries
    std::optional<int> scale;
};

struct TextureUnit {
    std::string path;               ///< /materials/m/extensions/TESSERA_m3g/textures/u
    const json* textureInfo = nullptr; ///< the glTF textureInfo (in ctx.doc), or null
    int cubeMap = -1;               ///< index into Document::cubeMaps, or -1
    std::optional<Texture::Function> function;
    bool combine = false;
    std::optional<CombineChannel> rgb, alpha;
    std::optional<glm::vec4> blendColor;
    std::optional<Texture::Coordinates> coordinates;
    std::optional<glm::mat4> matrix;
    int projectorNode = -1;         ///< projector.node, or -1
    int bumpLightNode = -1;         ///< bumpLight.node, or -1
    std::optional<Image2D::Format> format;
};

struct FogSpec {
    std::optional<Fog::Mode> mode;
    std::optional<glm::vec3> color;
    std::optional<float> density, near, far;
};

struct MaterialExt {
    std::optional<int> layer;
    bool lightingNull = false; ///< `lighting: null`: no Material
    std::optional<Lighting> lighting;
    std::optional<Polygon> polygon;
    std::optional<Compositing> compositing;
    std::optional<std::vector<TextureUnit>> textures;
    bool fogNull = false; ///< `fog: null`: no fog, not even the scene's
    std::optional<FogSpec> fog;
};

struct BackgroundSpec {
    std::optional<glm::vec4> color;
    int image = -1;
    std::optional<std::array<Background::ImageMode, 2>> imageMode;
    std::optional<std::array<int, 4>> crop;
    std::optional<bool> colorClear, depthClear;
};

struct SceneExt {
    int activeCamera = -1; ///< a node index (§3.3), -1 when absent
    std::optional<BackgroundSpec> background;
    std::optional<FogSpec> fog;
};

struct NodeExt {
    std::optional<float> alphaFactor;
    std::optional<bool> renderingEnabled, pickingEnabled;
    std::optional<int> scope;
};

struct LightExt {
    std::optional<Light::Mode> mode;
    std::optional<glm::vec3> attenuation;
    std::optional<float> spotExponent;
    std::optional<int> scope;
};

struct CubeMap {
    std::string path; ///< /extensions/TESSERA_m3g/cubeMaps/i
    bool render = false;
    std::array<int, 6> faces{-1, -1, -1, -1, -1, -1}; ///< image indices +X, −X, +Y, −Y, +Z, −Z
    int sampler = -1;
    int renderNode = -1, renderSize = 0;
    float renderNear = 0.0f, renderFar = 0.0f;
};

/// Everything the file says through TESSERA_m3g, by glTF index.
struct Document {
    std::map<int, MaterialExt> materials;
    std::map<int, SceneExt> scenes;
    std::map<int, NodeExt> nodes;
    std::map<int, LightExt> lights; ///< KHR_lights_punctual light index
    std::vector<CubeMap> cubeMaps;
    bool anyAmbientLight = false;   ///< some light has mode AMBIENT (§3.2)

    /// Filled by the build phase: engine objects that refer to nodes, bound once the
    /// whole tree exists (M3gScene.h bindNodeReferences). `path` is the JSON path of
    /// the node reference, for errors.
    struct Binding {
        Texture* texture;
        int node;
        std::string path;
        int cubeMap = -1; ///< renderedCubes: the index into cubeMaps
    };
    std::vector<Binding> projectors, bumpLights, renderedCubes;
};

/// Reads and checks every TESSERA_m3g object of ctx.doc (validate phase; needs
/// the root arrays to have been checked). Throws ImportError with the JSON path.
Document parseM3gExtension(const Context& ctx);

/// The extension of material `m` (-1: glTF's default material), or null.
const MaterialExt* materialExt(const Context& ctx, int m);

} // namespace tessera::loaders::gltf::m3g
