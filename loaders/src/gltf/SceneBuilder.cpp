// Build phase: the chosen glTF scene → a tessera::World (GLTF-MAPPING.md §1).
// Each glTF node becomes a Group carrying its TRS (or matrix); the node's mesh
// primitives (one Mesh each), its camera and its light become children of that
// Group with identity transforms, in that order, followed by the node's children.
// Then the implicit ambient light, the default camera (from the scene's bounds)
// when there is none, and the headlight when there is no light node at all.
//
// A file without scenes imports as an empty world with a warning (glTF 2.0 §3.3
// lets a client render nothing when no scene is given; importing stray nodes
// would guess the author's intent).
#include "AccessorReader.h"
#include "AnimationBuilder.h"
#include "GltfContext.h"
#include "Instancing.h"
#include "LinePrimitives.h"
#include "M3gScene.h"
#include "MaterialMapping.h"
#include "MorphBuilder.h"
#include "NodeVisibility.h"
#include "SceneObjects.h"
#include "SkinBuilder.h"
#include "StoredPose.h"
#include "Extras.h"

#include <engine/Group.h>
#include <engine/Light.h>
#include <engine/Mesh.h>
#include <engine/TriangleStripArray.h>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace tessera::loaders::gltf {

namespace {

constexpr int MAX_LIGHTS = 8; // GLES 1.1 GL_MAX_LIGHTS; lights beyond are ignored

const char* modeName(int mode) {
    static const char* names[] = {"POINTS", "LINES", "LINE_LOOP", "LINE_STRIP",
                                  "TRIANGLES", "TRIANGLE_STRIP", "TRIANGLE_FAN"};
    return mode >= 0 && mode <= 6 ? names[mode] : "?";
}

/// A primitive's vertex and index data, shared by every node that instances it.
struct BuiltPrimitive {
    bool skipped = true;
    Ref<VertexBuffer> vertices;
    Ref<IndexBuffer> indices;
    bool vertexColors = false;
    int material = -1;
    std::vector<glm::vec3> positions; ///< object space, for the default camera's bounds
    std::size_t sourceCount = 0;          ///< the accessors' element count
    std::vector<std::uint32_t> corners;   ///< when un-indexed: vertex i is source vertex corners[i]
};

Ref<VertexArray> makeArray(const AccessorData& a) {
    VertexArray::ComponentType type = VertexArray::FLOAT;
    switch (a.componentType) {
    case 5120: type = VertexArray::BYTE; break;
    case 5121: type = VertexArray::UNSIGNED_BYTE; break;
    case 5122: type = VertexArray::SHORT; break;
    case 5123: type = VertexArray::UNSIGNED_SHORT; break;
    default: type = VertexArray::FLOAT; break;
    }
    auto array = std::make_shared<VertexArray>(int(a.count), a.components, type, a.normalized);
    const int n = int(a.count);
    auto copy = [&](auto tag) {
        using T = decltype(tag);
        std::vector<T> values(a.bytes.size() / sizeof(T));
        std::memcpy(values.data(), a.bytes.data(), values.size() * sizeof(T));
        array->set(0, n, std::span<const T>(values));
    };
    switch (type) {
    case VertexArray::BYTE: copy(std::int8_t{}); break;
    case VertexArray::UNSIGNED_BYTE: copy(std::uint8_t{}); break;
    case VertexArray::SHORT: copy(std::int16_t{}); break;
    case VertexArray::UNSIGNED_SHORT: copy(std::uint16_t{}); break;
    default: copy(float{}); break;
    }
    return array;
}

/// Un-indexes `a`: element k of the result is element corners[k] of `a`.
AccessorData gather(const AccessorData& a, const std::vector<std::uint32_t>& corners) {
    AccessorData out = a;
    const std::size_t e = a.elementSize();
    out.count = corners.size();
    out.bytes.resize(corners.size() * e);
    for (std::size_t k = 0; k < corners.size(); ++k)
        std::memcpy(out.bytes.data() + k * e, a.bytes.data() + std::size_t(corners[k]) * e, e);
    return out;
}

class SceneBuilder {
public:
    explicit SceneBuilder(Context& c) : ctx(c), materials(c) {}

    ImportResult run() {
        ImportResult result;
        result.world = std::make_shared<World>();
        result.world->setBackground(std::make_shared<Background>());
        objects.resize(ctx.model.nodes.size());
        const auto& scenes = ctx.model.scenes;
        int scene = ctx.options.scene;
        if (scene >= 0) {
            if (std::size_t(scene) >= scenes.size())
                ctx.fail(Kind::NotFound, "/scenes",
                         "scene " + std::to_string(scene) + " was requested, the file has " +
                             std::to_string(scenes.size()));
        } else {
            scene = ctx.doc.contains("scene") ? ctx.doc["scene"].get<int>() : 0;
        }
        if (scenes.empty()) {
            ctx.warn("", "the file has no scenes: the world is empty");
        } else {
            for (int root : scenes[std::size_t(scene)].nodes) result.world->addChild(buildTree(root, result));
            result.world->setName(scenes[std::size_t(scene)].name);
        }
        // Skinned meshes at the root: their joints give the world placement (SkinBuilder.h).
        for (const auto& m : skins.meshes()) result.world->addChild(m);

        // The implicit global ambient of GL's light model (0.2, 0.2, 0.2), unless
        // the file has an AMBIENT light of its own (§3.2).
        if (m3g::wantsImplicitAmbient(ctx)) {
            auto ambient = std::make_shared<Light>();
            ambient->setMode(Light::AMBIENT);
            ambient->setColor(glm::vec3(0.2f));
            ambient->setIntensity(1.0f);
            ambient->setName("ambient");
            result.world->addChild(ambient);
            result.ambient = ambient.get();
        }

        if (result.cameras.empty()) addDefaultCamera(result);
        result.world->setActiveCamera(result.cameras.front());
        if (!scenes.empty()) m3g::applyScene(ctx, scene, *result.world, nodeObjects);
        m3g::bindNodeReferences(ctx, nodeObjects);

        if (!sawLightNode) {
            // A headlight: a sibling of the active camera with an identity transform,
            // so it shines along the camera's −Z, its view direction.
            auto headlight = std::make_shared<Light>();
            headlight->setMode(Light::DIRECTIONAL);
            headlight->setColor(glm::vec3(1.0f));
            headlight->setIntensity(1.0f);
            headlight->setName("headlight");
            auto* parent = dynamic_cast<Group*>(result.world->getActiveCamera()->getParent());
            (parent ? parent : result.world.get())->addChild(headlight);
            result.headlight = headlight.get();
            result.defaultLight = true;
        }
        result.animations = buildAnimations(ctx, objects);
        result.storedPose = StoredPose::capture(*result.world); // what apply() restores
        keepExtras(ctx, objects, result, scenes.empty() ? -1 : scene);
        return result;
    }

private:
    Context& ctx;
    MaterialMapper materials;
    SceneObjects objects;
    SkinBuilder skins{ctx, objects};
    MorphBuilder morphs{ctx, objects};
    std::map<std::pair<int, int>, BuiltPrimitive> primitives;
    int lightCount = 0;
    m3g::NodeObjects nodeObjects; ///< glTF node → its Group, Camera, Light (TESSERA_m3g references)
    bool sawLightNode = false;
    std::int64_t instanceBudget = ctx.options.maxInstances; // EXT_mesh_gpu_instancing, whole import
    glm::vec3 boundsMin{std::numeric_limits<float>::infinity()};
    glm::vec3 boundsMax{-std::numeric_limits<float>::infinity()};

    /// The Groups for node `root` and its descendants. A loop over an explicit stack,
    /// not recursion: a hierarchy maxNodeDepth (1024) deep must not need a deep call
    /// stack (a sanitizer build's frames overflowed 8 MiB at depth ~1300). Nodes are
    /// built in the recursive order — each before its children, the children in
    /// order — which decides which lights fit in MAX_LIGHTS and the camera order.
    Ref<Group> buildTree(int root, ImportResult& result) {
        struct Pending {
            int node;
            Group* parent; ///< null for `root`
            glm::mat4 parentWorld;
        };
        std::vector<Pending> pending{{root, nullptr, glm::mat4(1.0f)}};
        Ref<Group> top;
        while (!pending.empty()) {
            const Pending p = pending.back();
            pending.pop_back();
            glm::mat4 world(1.0f);
            Ref<Group> group = buildNode(p.node, p.parentWorld, world, result);
            if (p.parent) p.parent->addChild(group);
            else top = group;
            const auto& children = ctx.model.nodes[std::size_t(p.node)].children;
            for (auto c = children.rbegin(); c != children.rend(); ++c) pending.push_back({*c, group.get(), world});
        }
        return top;
    }

    /// Node `index`'s Group with its meshes, camera and light (not its child nodes);
    /// `world` receives its world matrix.
    Ref<Group> buildNode(int index, const glm::mat4& parentWorld, glm::mat4& world, ImportResult& result) {
        const auto& node = ctx.model.nodes[std::size_t(index)];
        const std::string path = pointer("/nodes", index);
        auto group = std::make_shared<Group>();
        group->setName(node.name);
        objects.nodes[std::size_t(index)].push_back(group.get());
        objects.hasMatrix[std::size_t(index)] = node.matrix.size() == 16;
        nodeObjects.groups[index] = group.get();
        glm::mat4 local(1.0f);
        if (node.matrix.size() == 16) {
            float m[16];
            for (int i = 0; i < 16; ++i) m[i] = float(node.matrix[std::size_t(i)]);
            local = glm::make_mat4(m); // glTF matrices are column-major, as glm's
            group->setTransform(local);
        } else {
            if (node.translation.size() == 3)
                group->setTranslation(glm::vec3(float(node.translation[0]), float(node.translation[1]),
                                                float(node.translation[2])));
            if (node.rotation.size() == 4) // glTF (x, y, z, w) → glm::quat(w, x, y, z)
                group->setOrientation(glm::quat(float(node.rotation[3]), float(node.rotation[0]),
                                                float(node.rotation[1]), float(node.rotation[2])));
            if (node.scale.size() == 3)
                group->setScale(glm::vec3(float(node.scale[0]), float(node.scale[1]), float(node.scale[2])));
            local = group->getCompositeTransform();
        }
        world = parentWorld * local;
        const bool flip = glm::determinant(world) < 0.0f;

        if (node.mesh >= 0) {
            if (auto instances = readInstances(ctx, index, instanceBudget)) {
                for (std::size_t i = 0; i < instances->size(); ++i) {
                    auto instance = instanceGroup((*instances)[i], node.name, i);
                    const glm::mat4 at = world * instance->getCompositeTransform();
                    addMesh(*instance, index, node.mesh, at, glm::determinant(at) < 0.0f);
                    group->addChild(instance);
                }
            } else {
                addMesh(*group, index, node.mesh, world, flip);
            }
        }
        if (node.camera >= 0) {
            auto camera = makeCamera(node.camera);
            if (!node.name.empty()) camera->setName(node.name);
            SceneObjects::record(objects.cameras, node.camera, camera.get());
            result.cameras.push_back(camera.get());
            nodeObjects.cameras[index] = camera.get();
            group->addChild(camera);
        }
        addLight(*group, index, path);
        m3g::applyNode(ctx, index, *group);
        applyNodeVisibility(ctx, index, *group);
        return group;
    }

    Ref<Camera> makeCamera(int index) {
        const auto& c = ctx.model.cameras[std::size_t(index)];
        auto camera = std::make_shared<Camera>();
        camera->setName(c.name);
        if (c.type == "perspective") {
            const auto& p = c.perspective;
            const float far = p.zfar > 0.0 ? float(p.zfar) : std::numeric_limits<float>::infinity();
            camera->setPerspective(glm::degrees(float(p.yfov)), float(p.aspectRatio), float(p.znear), far);
        } else {
            const auto& o = c.orthographic;
            camera->setParallel(2.0f * std::fabs(float(o.ymag)), std::fabs(float(o.xmag / o.ymag)),
                                float(o.znear), float(o.zfar));
        }
        return camera;
    }

    void addLight(Group& group, int nodeIndex, const std::string& path) {
        const json& n = ctx.doc["nodes"][std::size_t(nodeIndex)];
        if (!n.contains("extensions") || !n["extensions"].contains("KHR_lights_punctual")) return;
        sawLightNode = true;
        const std::string lp = path + "/extensions/KHR_lights_punctual/light";
        const int li = n["extensions"]["KHR_lights_punctual"]["light"].get<int>();
        const bool ambientMode = m3g::isAmbientLight(ctx, li); // takes no GL light slot
        if (lightCount >= MAX_LIGHTS && !ambientMode) {
            ctx.warn(lp, "more than " + std::to_string(MAX_LIGHTS) + " lights; this one is ignored");
            return;
        }
        if (!ambientMode) ++lightCount;
        const json& l = ctx.doc["extensions"]["KHR_lights_punctual"]["lights"][std::size_t(li)];
        auto light = std::make_shared<Light>();
        const std::string type = l["type"].get<std::string>();
        glm::vec3 color(1.0f);
        if (l.contains("color"))
            color = {l["color"][0].get<float>(), l["color"][1].get<float>(), l["color"][2].get<float>()};
        light->setColor(color);
        light->setIntensity(l.contains("intensity") ? l["intensity"].get<float>() : 1.0f);
        if (type == "directional") {
            light->setMode(Light::DIRECTIONAL);
        } else {
            light->setMode(type == "spot" ? Light::SPOT : Light::OMNI);
            light->setAttenuation(0.0f, 0.0f, 1.0f);
            if (type == "spot") {
                const json& s = l["spot"];
                const float outer = s.contains("outerConeAngle") ? s["outerConeAngle"].get<float>()
                                                                 : 0.7853981633974483f;
                light->setSpotAngle(std::min(glm::degrees(outer), 90.0f));
                light->setSpotExponent(0.0f);
            }
        }
        const std::string& nodeName = ctx.model.nodes[std::size_t(nodeIndex)].name;
        light->setName(!nodeName.empty() ? nodeName
                                         : (l.contains("name") && l["name"].is_string()
                                                ? l["name"].get<std::string>()
                                                : std::string()));
        m3g::applyLight(ctx, li, *light);
        nodeObjects.lights[nodeIndex] = light.get();
        SceneObjects::record(objects.lights, li, light.get());
        group.addChild(light);
    }

    void addMesh(Group& group, int nodeIndex, int meshIndex, const glm::mat4& world, bool flip) {
        const auto& mesh = ctx.model.meshes[std::size_t(meshIndex)];
        for (std::size_t k = 0; k < mesh.primitives.size(); ++k) {
            auto key = std::make_pair(meshIndex, int(k));
            auto it = primitives.find(key);
            if (it == primitives.end()) it = primitives.emplace(key, buildPrimitive(meshIndex, int(k))).first;
            const BuiltPrimitive& p = it->second;
            if (p.skipped) continue;
            auto app = materials.appearance(p.material, p.vertexColors, flip);
            objects.recordAppearance(p.material, app.get());
            Ref<Mesh> m;
            SkinBuilder::Built skinned;
            if (skins.isSkinned(nodeIndex)) {
                if (morphs.hasTargets(meshIndex, int(k)))
                    ctx.warn(pointer("/meshes", meshIndex, "primitives", k, "targets"),
                             "the engine cannot morph a skinned mesh; the skin is used, the targets ignored");
                skinned = skins.build(nodeIndex, int(k), p.vertices, p.indices, app, p.sourceCount, p.corners,
                                      p.positions);
                m = skinned.mesh; // placed at the World's root by run()
            } else if (morphs.hasTargets(meshIndex, int(k))) {
                m = morphs.build(nodeIndex, int(k), p.vertices, p.indices, app, p.sourceCount, p.corners);
            }
            if (!m) m = std::make_shared<Mesh>(p.vertices, std::vector<Ref<IndexBuffer>>{p.indices},
                                               std::vector<Ref<Appearance>>{app});
            m->setName(mesh.name);
            SceneObjects::record(objects.meshes, meshIndex, m.get());
            if (!skinned.mesh) group.addChild(m);
            const glm::mat4 toWorld = skinned.mesh ? glm::mat4(1.0f) : world;
            for (const glm::vec3& v : skinned.mesh ? skinned.bounds : p.positions) {
                const glm::vec3 w = glm::vec3(toWorld * glm::vec4(v, 1.0f));
                if (!std::isfinite(w.x) || !std::isfinite(w.y) || !std::isfinite(w.z)) continue;
                boundsMin = glm::min(boundsMin, w);
                boundsMax = glm::max(boundsMax, w);
            }
        }
    }

    /// Checks that accessor `a`, used as `semantic`, has an allowed shape.
    void checkAttribute(const AccessorData& a, const std::string& semantic, const std::string& path,
                        std::initializer_list<int> types, std::initializer_list<int> components,
                        bool normalizedIntegers) {
        const bool typeOk = std::find(types.begin(), types.end(), a.componentType) != types.end();
        const bool compOk = std::find(components.begin(), components.end(), a.components) != components.end();
        const bool normOk = !normalizedIntegers || a.componentType == 5126 || a.normalized;
        if (!typeOk || !compOk || !normOk)
            ctx.fail(Kind::Malformed, path,
                     "accessor " + std::to_string(a.index) + " has a type or componentType " +
                         semantic + " does not allow");
    }

    BuiltPrimitive buildPrimitive(int meshIndex, int k) {
        BuiltPrimitive out;
        const auto& prim = ctx.model.meshes[std::size_t(meshIndex)].primitives[std::size_t(k)];
        const std::string path = pointer("/meshes", meshIndex, "primitives", k);
        const int mode = prim.mode < 0 ? 4 : prim.mode;
        auto pos = prim.attributes.find("POSITION");
        if (pos == prim.attributes.end()) {
            ctx.warn(path + "/attributes", "the primitive has no POSITION; skipped");
            return out;
        }
        out.material = prim.material;
        const MaterialInfo info = materialInfo(ctx, prim.material);
        const auto attrPath = [&](const std::string& s) { return pointer(path + "/attributes", s); };

        AccessorData positions = readAccessor(ctx, pos->second);
        checkAttribute(positions, "POSITION", attrPath("POSITION"), {5126, 5120, 5121, 5122, 5123}, {3}, false);
        const std::size_t vertexCount = positions.count;
        out.sourceCount = vertexCount;
        std::optional<AccessorData> normals, colors, tangents;
        std::vector<std::pair<int, AccessorData>> texCoords;
        for (const auto& [semantic, accessor] : prim.attributes) {
            if (semantic == "POSITION") continue;
            const std::string ap = attrPath(semantic);
            const int index = accessor; // clang 14 cannot capture a structured binding
            auto read = [&]() {
                AccessorData a = readAccessor(ctx, index);
                if (a.count != vertexCount)
                    ctx.fail(Kind::Malformed, ap,
                             "accessor " + std::to_string(index) + " has " + std::to_string(a.count) +
                                 " elements, POSITION has " + std::to_string(vertexCount));
                return a;
            };
            if (semantic == "NORMAL") {
                normals = read();
                checkAttribute(*normals, semantic, ap, {5126, 5120, 5122}, {3}, true);
            } else if (semantic == "TANGENT") {
                tangents = read();
                checkAttribute(*tangents, semantic, ap, {5126, 5120, 5122}, {4}, true);
            } else if (semantic == "COLOR_0") {
                colors = read();
                checkAttribute(*colors, semantic, ap, {5126, 5121, 5123}, {3, 4}, true);
            } else if (semantic.rfind("TEXCOORD_", 0) == 0) {
                const int set = std::atoi(semantic.c_str() + 9);
                if (set >= VertexBuffer::MAX_TEXTURE_UNITS) {
                    ctx.warn(ap, semantic + " is beyond the supported texture coordinate sets; ignored");
                    continue;
                }
                texCoords.emplace_back(set, read());
                checkAttribute(texCoords.back().second, semantic, ap, {5126, 5120, 5121, 5122, 5123}, {2}, false);
            } else if (semantic.rfind("COLOR_", 0) == 0) {
                ctx.warn(ap, semantic + " is not supported; ignored");
            }
        }

        // Triangle list with GL's winding and provoking vertex (§3.15).
        std::vector<std::uint32_t> source;
        if (prim.indices >= 0) {
            source = readIndices(ctx, prim.indices, vertexCount, path);
        } else {
            source.resize(vertexCount);
            for (std::size_t i = 0; i < vertexCount; ++i) source[i] = std::uint32_t(i);
        }
        std::vector<std::uint32_t> triangles; // or the point / segment list (mode < 4)
        IndexBuffer::PrimitiveType type = IndexBuffer::TRIANGLES;
        if (mode < 4) {
            type = mode == 0 ? IndexBuffer::POINTS : IndexBuffer::LINES;
            bool dropped = false;
            triangles = pointOrLineList(mode, source, dropped);
            if (dropped)
                ctx.warn(path, "LINES with " + std::to_string(source.size()) +
                                   " vertices: the last unpaired vertex is ignored");
        } else if (mode == 4) {
            if (source.size() % 3 != 0)
                ctx.warn(path, "TRIANGLES with " + std::to_string(source.size()) +
                                   " vertices: the last incomplete triangle is ignored");
            triangles.assign(source.begin(), source.begin() + std::ptrdiff_t(source.size() / 3 * 3));
        } else if (source.size() >= 3) {
            if (mode == 5) TriangleStripArray::appendStrip(source, triangles);
            else TriangleStripArray::appendFan(source, triangles);
        }
        if (triangles.empty()) {
            ctx.warn(path, std::string("the ") + modeName(mode) + " primitive has nothing to draw; skipped");
            return out;
        }

        // Without NORMAL: flat normals, one per triangle, on un-indexed vertices
        // (points and lines: GL's initial current normal (0, 0, 1), below).
        std::vector<float> flatNormals;
        if (!normals && type == IndexBuffer::TRIANGLES) {
            out.corners = triangles;
            positions = gather(positions, triangles);
            if (colors) colors = gather(*colors, triangles);
            if (tangents) tangents = gather(*tangents, triangles);
            for (auto& tc : texCoords) tc.second = gather(tc.second, triangles);
            flatNormals.resize(triangles.size() * 3);
            for (std::size_t t = 0; t < triangles.size() / 3; ++t) {
                glm::vec3 v[3];
                for (int c = 0; c < 3; ++c)
                    v[c] = {positions.get(3 * t + std::size_t(c), 0), positions.get(3 * t + std::size_t(c), 1),
                            positions.get(3 * t + std::size_t(c), 2)};
                glm::vec3 n = glm::cross(v[1] - v[0], v[2] - v[0]);
                const float len = glm::length(n);
                n = len > 0.0f && std::isfinite(len) ? n / len : glm::vec3(0.0f, 0.0f, 1.0f);
                for (int c = 0; c < 3; ++c)
                    std::memcpy(&flatNormals[(3 * t + std::size_t(c)) * 3], &n[0], sizeof(float) * 3);
            }
            for (std::size_t i = 0; i < triangles.size(); ++i) triangles[i] = std::uint32_t(i);
        }

        auto vb = std::make_shared<VertexBuffer>();
        vb->setPositions(makeArray(positions));
        if (normals) {
            vb->setNormals(makeArray(*normals));
        } else if (type != IndexBuffer::TRIANGLES) {
            std::vector<float> up(positions.count * 3, 0.0f);
            for (std::size_t i = 0; i < positions.count; ++i) up[3 * i + 2] = 1.0f;
            auto n = std::make_shared<VertexArray>(int(positions.count), 3, VertexArray::FLOAT);
            n->set(0, int(positions.count), std::span<const float>(up));
            vb->setNormals(n);
        } else {
            auto n = std::make_shared<VertexArray>(int(positions.count), 3, VertexArray::FLOAT);
            n->set(0, int(positions.count), std::span<const float>(flatNormals));
            vb->setNormals(n);
        }
        if (colors) {
            // COLOR_0 × baseColorFactor (the material colour it multiplies).
            const bool alpha = colors->components == 4 || info.baseColor.a != 1.0f;
            const int nc = alpha ? 4 : 3;
            std::vector<float> values(colors->count * std::size_t(nc));
            for (std::size_t i = 0; i < colors->count; ++i)
                for (int c = 0; c < nc; ++c) {
                    const float v = c < colors->components ? colors->get(i, c) : 1.0f;
                    values[i * std::size_t(nc) + std::size_t(c)] = v * info.baseColor[c];
                }
            auto ca = std::make_shared<VertexArray>(int(colors->count), nc, VertexArray::FLOAT);
            ca->set(0, int(colors->count), std::span<const float>(values));
            vb->setColors(ca);
            out.vertexColors = true;
        } else if (info.unlit) {
            vb->setDefaultColor(info.baseColor);
        }
        for (const auto& [set, tc] : texCoords) vb->setTexCoords(set, makeArray(tc));
        if (tangents) vb->setTangents(makeArray(*tangents)); // for TESSERA_m3g bumpLight

        out.positions.resize(positions.count);
        for (std::size_t i = 0; i < positions.count; ++i)
            out.positions[i] = {positions.get(i, 0), positions.get(i, 1), positions.get(i, 2)};
        out.vertices = vb;
        out.indices = std::make_shared<IndexBuffer>(type, std::move(triangles));
        out.skipped = false;
        return out;
    }

    /// GLTF-MAPPING.md §1 "no camera": from the box of all transformed vertices.
    void addDefaultCamera(ImportResult& result) {
        glm::vec3 c(0.0f);
        float r = 1.0f; // an empty scene: a unit sphere at the origin
        if (boundsMin.x <= boundsMax.x) {
            c = 0.5f * (boundsMin + boundsMax);
            r = 0.5f * glm::length(boundsMax - boundsMin);
            if (!(r > 0.0f)) r = 1.0f; // a single point: a unit sphere around it
        }
        const float fovy = glm::radians(45.0f);
        const float aspect = ctx.options.viewportAspect > 0.0f ? ctx.options.viewportAspect : 1.0f;
        const float fovx = 2.0f * std::atan(std::tan(fovy / 2.0f) * aspect);
        const float f = std::min(fovy, fovx);
        const float d = r / std::sin(f / 2.0f);
        const glm::vec3 eye = c + d * glm::normalize(glm::vec3(0.0f, 0.35f, 1.0f));
        const glm::mat4 view = glm::lookAt(eye, c, glm::vec3(0.0f, 1.0f, 0.0f));
        const glm::mat4 toWorld = glm::inverse(view);

        auto holder = std::make_shared<Group>();
        holder->setName("default camera");
        holder->setTranslation(eye);
        holder->setOrientation(glm::quat_cast(glm::mat3(toWorld)));
        auto camera = std::make_shared<Camera>();
        camera->setName("default camera");
        camera->setPerspective(45.0f, 0.0f, 0.5f * (d - r), 1.5f * (d + r));
        holder->addChild(camera);
        result.world->addChild(holder);
        result.cameras.push_back(camera.get());
        result.defaultCamera = true;
    }
};

} // namespace

ImportResult buildScene(Context& ctx) { return SceneBuilder(ctx).run(); }

} // namespace tessera::loaders::gltf
