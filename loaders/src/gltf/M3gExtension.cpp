// The strict schema of TESSERA_m3g (GLTF-MAPPING.md §2): reads each extension
// object of the raw JSON into m3g::Document. Unknown fields are errors, not
// warnings, because a file that requires the extension is "fully specified" by
// the page: a typo would otherwise silently fall back to the default mapping.
// Index references are checked here, in the validate phase, so that the build
// phase can use them without checks; the few things that need decoded images
// (cube-map face sizes, background formats) are checked when building.
#include "M3gExtension.h"

#include <engine/Appearance.h>

#include <cmath>
#include <initializer_list>
#include <limits>
#include <utility>

namespace tessera::loaders::gltf::m3g {

namespace {

template <class E> struct Named {
    const char* name;
    E value;
};

std::string listOf(const auto& table) {
    std::string s;
    for (const auto& e : table) s += (s.empty() ? "" : ", ") + std::string(e.name);
    return s;
}

using CM = CompositingMode;
using TC = TextureCombiner;

const Named<CM::Blending> BLENDINGS[] = {
    {"REPLACE", CM::REPLACE}, {"ALPHA", CM::ALPHA}, {"ALPHA_ADD", CM::ALPHA_ADD}, {"MODULATE", CM::MODULATE},
    {"MODULATE_X2", CM::MODULATE_X2}, {"ADD", CM::ADD}, {"ALPHA_PREMULTIPLIED", CM::ALPHA_PREMULTIPLIED}};
const Named<Blender::Factor> FACTORS[] = {
    {"ZERO", Blender::ZERO}, {"ONE", Blender::ONE}, {"SRC_COLOR", Blender::SRC_COLOR},
    {"ONE_MINUS_SRC_COLOR", Blender::ONE_MINUS_SRC_COLOR}, {"DST_COLOR", Blender::DST_COLOR},
    {"ONE_MINUS_DST_COLOR", Blender::ONE_MINUS_DST_COLOR}, {"SRC_ALPHA", Blender::SRC_ALPHA},
    {"ONE_MINUS_SRC_ALPHA", Blender::ONE_MINUS_SRC_ALPHA}, {"DST_ALPHA", Blender::DST_ALPHA},
    {"ONE_MINUS_DST_ALPHA", Blender::ONE_MINUS_DST_ALPHA}, {"CONSTANT_COLOR", Blender::CONSTANT_COLOR},
    {"ONE_MINUS_CONSTANT_COLOR", Blender::ONE_MINUS_CONSTANT_COLOR}, {"CONSTANT_ALPHA", Blender::CONSTANT_ALPHA},
    {"ONE_MINUS_CONSTANT_ALPHA", Blender::ONE_MINUS_CONSTANT_ALPHA},
    {"SRC_ALPHA_SATURATE", Blender::SRC_ALPHA_SATURATE}};
const Named<Blender::Equation> EQUATIONS[] = {{"ADD", Blender::FUNC_ADD},
                                              {"SUBTRACT", Blender::FUNC_SUBTRACT},
                                              {"REVERSE_SUBTRACT", Blender::FUNC_REVERSE_SUBTRACT},
                                              {"MIN", Blender::MIN},
                                              {"MAX", Blender::MAX}};
const Named<CM::LogicOp> LOGIC_OPS[] = {
    {"CLEAR", CM::LOGIC_CLEAR}, {"AND", CM::LOGIC_AND}, {"AND_REVERSE", CM::LOGIC_AND_REVERSE},
    {"COPY", CM::LOGIC_COPY}, {"AND_INVERTED", CM::LOGIC_AND_INVERTED}, {"NOOP", CM::LOGIC_NOOP},
    {"XOR", CM::LOGIC_XOR}, {"OR", CM::LOGIC_OR}, {"NOR", CM::LOGIC_NOR}, {"EQUIV", CM::LOGIC_EQUIV},
    {"INVERT", CM::LOGIC_INVERT}, {"OR_REVERSE", CM::LOGIC_OR_REVERSE}, {"COPY_INVERTED", CM::LOGIC_COPY_INVERTED},
    {"OR_INVERTED", CM::LOGIC_OR_INVERTED}, {"NAND", CM::LOGIC_NAND}, {"SET", CM::LOGIC_SET}};
// One list of compare-function names; CompositingMode's and Stencil's enums share GL's order.
const char* const COMPARE_NAMES[] = {"NEVER", "LESS", "EQUAL", "LEQUAL", "GREATER", "NOTEQUAL", "GEQUAL", "ALWAYS"};
template <class E> std::vector<Named<E>> compareTable(E never) {
    std::vector<Named<E>> t;
    for (int i = 0; i < 8; ++i) t.push_back({COMPARE_NAMES[i], static_cast<E>(int(never) + i)});
    return t;
}
const auto DEPTH_FUNCS = compareTable(CM::NEVER);
const auto STENCIL_FUNCS = compareTable(Stencil::NEVER);
const Named<Stencil::Operation> STENCIL_OPS[] = {
    {"KEEP", Stencil::KEEP}, {"ZERO", Stencil::ZERO}, {"REPLACE", Stencil::REPLACE}, {"INCR", Stencil::INCR},
    {"DECR", Stencil::DECR}, {"INCR_WRAP", Stencil::INCR_WRAP}, {"DECR_WRAP", Stencil::DECR_WRAP},
    {"INVERT", Stencil::INVERT}};
const Named<PolygonMode::Culling> CULLINGS[] = {
    {"BACK", PolygonMode::CULL_BACK}, {"FRONT", PolygonMode::CULL_FRONT}, {"NONE", PolygonMode::CULL_NONE}};
const Named<PolygonMode::Winding> WINDINGS[] = {{"CCW", PolygonMode::WINDING_CCW}, {"CW", PolygonMode::WINDING_CW}};
const Named<PolygonMode::Shading> SHADINGS[] = {{"SMOOTH", PolygonMode::SHADE_SMOOTH},
                                                {"FLAT", PolygonMode::SHADE_FLAT}};
const Named<Texture::Function> FUNCTIONS[] = {{"REPLACE", Texture::FUNC_REPLACE},
                                              {"MODULATE", Texture::FUNC_MODULATE},
                                              {"DECAL", Texture::FUNC_DECAL},
                                              {"BLEND", Texture::FUNC_BLEND},
                                              {"ADD", Texture::FUNC_ADD}};
const Named<TC::Function> COMBINE_FUNCTIONS[] = {
    {"REPLACE", TC::REPLACE}, {"MODULATE", TC::MODULATE}, {"ADD", TC::ADD}, {"ADD_SIGNED", TC::ADD_SIGNED},
    {"INTERPOLATE", TC::INTERPOLATE}, {"SUBTRACT", TC::SUBTRACT}, {"DOT3_RGB", TC::DOT3_RGB},
    {"DOT3_RGBA", TC::DOT3_RGBA}};
const Named<TC::Source> SOURCES[] = {
    {"TEXTURE", TC::TEXTURE}, {"CONSTANT", TC::CONSTANT}, {"PRIMARY", TC::PRIMARY}, {"PREVIOUS", TC::PREVIOUS}};
const Named<TC::Operand> OPERANDS[] = {{"SRC_COLOR", TC::SRC_COLOR},
                                       {"ONE_MINUS_SRC_COLOR", TC::ONE_MINUS_SRC_COLOR},
                                       {"SRC_ALPHA", TC::SRC_ALPHA},
                                       {"ONE_MINUS_SRC_ALPHA", TC::ONE_MINUS_SRC_ALPHA}};
const Named<Texture::Coordinates> COORDINATES[] = {
    {"TEXCOORD", Texture::TEXCOORD}, {"POSITION", Texture::POSITION}, {"OBJECT_LINEAR", Texture::OBJECT_LINEAR},
    {"EYE_LINEAR", Texture::EYE_LINEAR}, {"SPHERE_MAP", Texture::SPHERE_MAP},
    {"REFLECTION_MAP", Texture::REFLECTION_MAP}, {"NORMAL_MAP", Texture::NORMAL_MAP}};
const Named<Image2D::Format> FORMATS[] = {{"ALPHA", Image2D::ALPHA},
                                          {"LUMINANCE", Image2D::LUMINANCE},
                                          {"LUMINANCE_ALPHA", Image2D::LUMINANCE_ALPHA},
                                          {"RGB", Image2D::RGB},
                                          {"RGBA", Image2D::RGBA}};
const Named<Fog::Mode> FOG_MODES[] = {
    {"LINEAR", Fog::LINEAR}, {"EXP", Fog::EXPONENTIAL}, {"EXP2", Fog::EXPONENTIAL_SQUARED}};
const Named<Background::ImageMode> IMAGE_MODES[] = {{"BORDER", Background::BORDER}, {"REPEAT", Background::REPEAT}};
const Named<Light::Mode> LIGHT_MODES[] = {
    {"AMBIENT", Light::AMBIENT}, {"DIRECTIONAL", Light::DIRECTIONAL}, {"OMNI", Light::OMNI}, {"SPOT", Light::SPOT}};

constexpr double INF = std::numeric_limits<double>::infinity();

/// Typed reading with JSON paths; every failure is Kind::Malformed at the value's path.
class Reader {
public:
    explicit Reader(const Context& c) : ctx(c), doc(c.doc) {}

    const Context& ctx;
    const json& doc;

    [[noreturn]] void fail(const std::string& p, const std::string& problem) const {
        ctx.fail(Kind::Malformed, p, problem);
    }

    /// `o` must be an object whose keys are all in `allowed`.
    void object(const json& o, const std::string& p, std::initializer_list<const char*> allowed) const {
        if (!o.is_object()) fail(p, "must be an object");
        for (auto it = o.begin(); it != o.end(); ++it) {
            bool known = false;
            for (const char* a : allowed) known = known || it.key() == a;
            if (!known) fail(pointer(p, it.key()), "unknown field '" + it.key() + "'");
        }
    }
    const json* member(const json& o, const char* key) const {
        auto it = o.find(key);
        return it == o.end() ? nullptr : &*it;
    }
    bool boolean(const json& v, const std::string& p) const {
        if (!v.is_boolean()) fail(p, "must be a boolean");
        return v.get<bool>();
    }
    double number(const json& v, const std::string& p, double lo = -INF, double hi = INF) const {
        if (!v.is_number()) fail(p, "must be a number");
        const double x = v.get<double>();
        if (!std::isfinite(x)) fail(p, "must be finite");
        if (x < lo || x > hi) fail(p, "value " + v.dump() + " is out of range " + range(lo, hi));
        return x;
    }
    float real(const json& v, const std::string& p, double lo = -INF, double hi = INF) const {
        return float(number(v, p, lo, hi));
    }
    int integer(const json& v, const std::string& p, std::int64_t lo = std::numeric_limits<int>::min(),
                std::int64_t hi = std::numeric_limits<int>::max()) const {
        bool ok = v.is_number_integer();
        if (v.is_number_float()) {
            const double x = v.get<double>();
            ok = std::isfinite(x) && std::floor(x) == x && std::fabs(x) < 9.0e15;
        }
        if (!ok) fail(p, "must be an integer");
        const std::int64_t x = v.is_number_unsigned()
                                   ? std::int64_t(std::min<std::uint64_t>(v.get<std::uint64_t>(), INT64_MAX))
                                   : (v.is_number_integer() ? v.get<std::int64_t>() : std::int64_t(v.get<double>()));
        if (x < lo || x > hi)
            fail(p, "value " + std::to_string(x) + " is out of range " + range(double(lo), double(hi)));
        return int(x);
    }
    /// An index into the root array at `target` (a JSON pointer such as "/nodes").
    int index(const json& v, const std::string& p, const std::string& target, const char* what) const {
        const int i = integer(v, p, 0);
        const std::size_t n = countAt(target);
        if (std::size_t(i) >= n)
            fail(p, std::string(what) + " " + std::to_string(i) + " does not exist (the file has " +
                        std::to_string(n) + ")");
        return i;
    }
    std::size_t countAt(const std::string& target) const {
        const json* a = doc.contains(json::json_pointer(target)) ? &doc.at(json::json_pointer(target)) : nullptr;
        return a && a->is_array() ? a->size() : 0;
    }
    template <int N>
    glm::vec<N, float> vec(const json& v, const std::string& p, double lo = -INF, double hi = INF) const {
        if (!v.is_array() || v.size() != std::size_t(N))
            fail(p, "must be an array of " + std::to_string(N) + " numbers");
        glm::vec<N, float> out;
        for (int i = 0; i < N; ++i) out[i] = real(v[std::size_t(i)], pointer(p, i), lo, hi);
        return out;
    }
    template <class E, class Table> E name(const json& v, const std::string& p, const Table& table) const {
        if (!v.is_string()) fail(p, "must be a string");
        const std::string s = v.get<std::string>();
        for (const auto& e : table)
            if (s == e.name) return e.value;
        fail(p, "unknown value '" + s + "' (expected one of " + listOf(table) + ")");
    }

private:
    static std::string num(double x) {
        if (x == INF) return "∞";
        if (x == -INF) return "−∞";
        if (std::floor(x) == x && std::fabs(x) < 1e15) return std::to_string(std::int64_t(x));
        std::string s = std::to_string(x);
        while (s.size() > 1 && s.back() == '0') s.pop_back();
        return s;
    }
    static std::string range(double lo, double hi) { return "[" + num(lo) + ", " + num(hi) + "]"; }
};

/// The schema proper: one function per object of GLTF-MAPPING.md §2.
class Parser : Reader {
public:
    explicit Parser(const Context& c) : Reader(c) {}

    Document run() {
        Document out;
        root(out);
        // Lights first: whether any is AMBIENT is a file-wide fact (§3.2).
        const std::string lightsPath = "/extensions/KHR_lights_punctual/lights";
        if (doc.contains(json::json_pointer(lightsPath)))
            forEach(doc.at(json::json_pointer(lightsPath)), lightsPath, [&](const json& e, const std::string& p, int i) {
                out.lights[i] = light(e, p);
                if (out.lights[i].mode == Light::AMBIENT) out.anyAmbientLight = true;
            });
        forEach(array("materials"), "/materials",
                [&](const json& e, const std::string& p, int i) { out.materials[i] = material(e, p, out); });
        forEach(array("scenes"), "/scenes",
                [&](const json& e, const std::string& p, int i) { out.scenes[i] = scene(e, p); });
        forEach(array("nodes"), "/nodes", [&](const json& e, const std::string& p, int i) { out.nodes[i] = node(e, p); });
        return out;
    }

private:
    const json& array(const char* key) const {
        static const json empty = json::array();
        const json* a = member(doc, key);
        return a && a->is_array() ? *a : empty;
    }
    /// Calls f(extension, path, index) for each element of `a` that has TESSERA_m3g.
    template <class F> void forEach(const json& a, const std::string& base, F&& f) const {
        if (!a.is_array()) return;
        for (std::size_t i = 0; i < a.size(); ++i) {
            const json& e = a[i];
            if (!e.is_object()) continue;
            const json* ext = member(e, "extensions");
            if (!ext || !ext->is_object()) continue;
            const json* m = member(*ext, NAME);
            if (m) f(*m, pointer(base, i, "extensions", NAME), int(i));
        }
    }

    bool nodeHas(int node, const char* what) const {
        const json& n = doc["nodes"][std::size_t(node)];
        if (std::string(what) == "camera") return n.contains("camera");
        return n.contains("extensions") && n["extensions"].is_object() &&
               n["extensions"].contains("KHR_lights_punctual");
    }
    /// {"node": N} naming a node with a camera (or a light).
    int nodeRef(const json& v, const std::string& p, const char* needs) const {
        object(v, p, {"node"});
        const json* n = member(v, "node");
        if (!n) fail(p + "/node", "required property is missing");
        const int i = index(*n, p + "/node", "/nodes", "node");
        if (!nodeHas(i, needs))
            fail(p + "/node", "node " + std::to_string(i) + " has no " +
                                  (std::string(needs) == "camera" ? "camera" : "KHR_lights_punctual light"));
        return i;
    }

    void root(Document& out) const {
        const json* ext = member(doc, "extensions");
        if (!ext || !ext->is_object()) return;
        const json* m = member(*ext, NAME);
        if (!m) return;
        const std::string p = "/extensions/TESSERA_m3g";
        object(*m, p, {"cubeMaps"});
        const json* cubes = member(*m, "cubeMaps");
        if (!cubes) return;
        if (!cubes->is_array()) fail(p + "/cubeMaps", "must be an array");
        for (std::size_t i = 0; i < cubes->size(); ++i) {
            const std::string cp = pointer(p, "cubeMaps", i);
            const json& c = (*cubes)[i];
            object(c, cp, {"faces", "sampler", "render"});
            CubeMap cube;
            cube.path = cp;
            const json* faces = member(c, "faces");
            const json* render = member(c, "render");
            if ((faces != nullptr) == (render != nullptr))
                fail(cp, "a cube map needs exactly one of 'faces' and 'render'");
            if (faces) {
                if (!faces->is_array() || faces->size() != 6)
                    fail(cp + "/faces", "must be an array of 6 image indices (+X, −X, +Y, −Y, +Z, −Z)");
                for (std::size_t f = 0; f < 6; ++f)
                    cube.faces[f] = index((*faces)[f], pointer(cp, "faces", f), "/images", "image");
                if (const json* s = member(c, "sampler")) cube.sampler = index(*s, cp + "/sampler", "/samplers", "sampler");
            } else {
                if (member(c, "sampler")) fail(cp + "/sampler", "a rendered cube map has no sampler");
                const std::string rp = cp + "/render";
                object(*render, rp, {"node", "size", "near", "far"});
                cube.render = true;
                const json* n = member(*render, "node");
                if (!n) fail(rp + "/node", "required property is missing");
                cube.renderNode = index(*n, rp + "/node", "/nodes", "node");
                const json* size = member(*render, "size");
                if (!size) fail(rp + "/size", "required property is missing");
                cube.renderSize = integer(*size, rp + "/size", 1, ctx.options.imageLimits.maxEdge);
                cube.renderNear = 0.1f;
                cube.renderFar = 100.0f;
                if (const json* v = member(*render, "near")) cube.renderNear = real(*v, rp + "/near", 0.0);
                if (const json* v = member(*render, "far")) cube.renderFar = real(*v, rp + "/far", 0.0);
                if (!(cube.renderNear > 0.0f)) fail(rp + "/near", "must be > 0");
                if (!(cube.renderFar > cube.renderNear)) fail(rp + "/far", "must be > near");
            }
            out.cubeMaps.push_back(cube);
        }
    }

    LightExt light(const json& e, const std::string& p) const {
        object(e, p, {"mode", "attenuation", "spotExponent", "scope"});
        LightExt out;
        if (const json* v = member(e, "mode")) out.mode = name<Light::Mode>(*v, p + "/mode", LIGHT_MODES);
        if (const json* v = member(e, "attenuation")) {
            out.attenuation = vec<3>(*v, p + "/attenuation", 0.0);
            if (out.attenuation->x + out.attenuation->y + out.attenuation->z <= 0.0f)
                fail(p + "/attenuation", "the attenuation terms are all zero");
        }
        if (const json* v = member(e, "spotExponent")) out.spotExponent = real(*v, p + "/spotExponent", 0.0, 128.0);
        if (const json* v = member(e, "scope")) out.scope = integer(*v, p + "/scope");
        return out;
    }

    NodeExt node(const json& e, const std::string& p) const {
        object(e, p, {"alphaFactor", "renderingEnabled", "pickingEnabled", "scope"});
        NodeExt out;
        if (const json* v = member(e, "alphaFactor")) out.alphaFactor = real(*v, p + "/alphaFactor", 0.0, 1.0);
        if (const json* v = member(e, "renderingEnabled")) out.renderingEnabled = boolean(*v, p + "/renderingEnabled");
        if (const json* v = member(e, "pickingEnabled")) out.pickingEnabled = boolean(*v, p + "/pickingEnabled");
        if (const json* v = member(e, "scope")) out.scope = integer(*v, p + "/scope");
        return out;
    }

    FogSpec fog(const json& e, const std::string& p) const {
        object(e, p, {"mode", "color", "density", "near", "far"});
        FogSpec out;
        if (const json* v = member(e, "mode")) out.mode = name<Fog::Mode>(*v, p + "/mode", FOG_MODES);
        if (const json* v = member(e, "color")) out.color = vec<3>(*v, p + "/color", 0.0, 1.0);
        if (const json* v = member(e, "density")) out.density = real(*v, p + "/density", 0.0);
        if (const json* v = member(e, "near")) out.near = real(*v, p + "/near");
        if (const json* v = member(e, "far")) out.far = real(*v, p + "/far");
        return out;
    }

    SceneExt scene(const json& e, const std::string& p) const {
        object(e, p, {"activeCamera", "background", "fog"});
        SceneExt out;
        if (const json* v = member(e, "activeCamera")) {
            out.activeCamera = index(*v, p + "/activeCamera", "/nodes", "node");
            if (!nodeHas(out.activeCamera, "camera"))
                fail(p + "/activeCamera", "node " + std::to_string(out.activeCamera) + " has no camera");
        }
        if (const json* v = member(e, "fog")) out.fog = fog(*v, p + "/fog");
        if (const json* b = member(e, "background")) {
            const std::string bp = p + "/background";
            object(*b, bp, {"color", "image", "imageMode", "crop", "colorClear", "depthClear"});
            BackgroundSpec bg;
            if (const json* v = member(*b, "color")) bg.color = vec<4>(*v, bp + "/color", 0.0, 1.0);
            if (const json* v = member(*b, "image")) bg.image = index(*v, bp + "/image", "/images", "image");
            if (const json* v = member(*b, "imageMode")) {
                if (!v->is_array() || v->size() != 2) fail(bp + "/imageMode", "must be an array of 2 names");
                bg.imageMode = {name<Background::ImageMode>((*v)[0], bp + "/imageMode/0", IMAGE_MODES),
                                name<Background::ImageMode>((*v)[1], bp + "/imageMode/1", IMAGE_MODES)};
            }
            if (const json* v = member(*b, "crop")) bg.crop = rectangle(*v, bp + "/crop");
            if (const json* v = member(*b, "colorClear")) bg.colorClear = boolean(*v, bp + "/colorClear");
            if (const json* v = member(*b, "depthClear")) bg.depthClear = boolean(*v, bp + "/depthClear");
            out.background = bg;
        }
        return out;
    }

    /// [x, y, width, height]: integers, width and height ≥ 0.
    std::array<int, 4> rectangle(const json& v, const std::string& p) const {
        if (!v.is_array() || v.size() != 4) fail(p, "must be an array of 4 integers [x, y, width, height]");
        return {integer(v[0], p + "/0"), integer(v[1], p + "/1"), integer(v[2], p + "/2", 0),
                integer(v[3], p + "/3", 0)};
    }

    MaterialExt material(const json& e, const std::string& p, const Document& d) const {
        object(e, p, {"layer", "lighting", "polygonMode", "compositingMode", "textures", "fog"});
        MaterialExt out;
        if (const json* v = member(e, "layer")) out.layer = integer(*v, p + "/layer", -63, 63);
        if (const json* v = member(e, "lighting")) {
            if (v->is_null()) out.lightingNull = true;
            else out.lighting = lighting(*v, p + "/lighting");
        }
        if (const json* v = member(e, "polygonMode")) out.polygon = polygon(*v, p + "/polygonMode");
        if (const json* v = member(e, "compositingMode")) out.compositing = compositing(*v, p + "/compositingMode");
        if (const json* v = member(e, "fog")) {
            if (v->is_null()) out.fogNull = true;
            else out.fog = fog(*v, p + "/fog");
        }
        if (const json* v = member(e, "textures")) {
            const std::string tp = p + "/textures";
            if (!v->is_array()) fail(tp, "must be an array");
            if (v->size() > std::size_t(Appearance::MAX_TEXTURE_UNITS))
                fail(tp, "has " + std::to_string(v->size()) + " units, more than the " +
                             std::to_string(Appearance::MAX_TEXTURE_UNITS) + " texture units");
            std::vector<TextureUnit> units;
            for (std::size_t u = 0; u < v->size(); ++u) units.push_back(unit((*v)[u], pointer(tp, u), d));
            out.textures = std::move(units);
        }
        return out;
    }

    Lighting lighting(const json& e, const std::string& p) const {
        object(e, p, {"ambient", "diffuse", "emissive", "specular", "shininess", "vertexColorTracking"});
        Lighting out;
        if (const json* v = member(e, "ambient")) out.ambient = vec<3>(*v, p + "/ambient", 0.0);
        if (const json* v = member(e, "diffuse")) out.diffuse = vec<4>(*v, p + "/diffuse", 0.0);
        if (const json* v = member(e, "emissive")) out.emissive = vec<3>(*v, p + "/emissive", 0.0);
        if (const json* v = member(e, "specular")) out.specular = vec<3>(*v, p + "/specular", 0.0);
        if (const json* v = member(e, "shininess")) out.shininess = real(*v, p + "/shininess", 0.0, 128.0);
        if (const json* v = member(e, "vertexColorTracking"))
            out.vertexColorTracking = boolean(*v, p + "/vertexColorTracking");
        return out;
    }

    Polygon polygon(const json& e, const std::string& p) const {
        object(e, p, {"culling", "winding", "shading", "twoSidedLighting", "localCameraLighting",
                      "perspectiveCorrection"});
        Polygon out;
        if (const json* v = member(e, "culling")) out.culling = name<PolygonMode::Culling>(*v, p + "/culling", CULLINGS);
        if (const json* v = member(e, "winding")) out.winding = name<PolygonMode::Winding>(*v, p + "/winding", WINDINGS);
        if (const json* v = member(e, "shading")) out.shading = name<PolygonMode::Shading>(*v, p + "/shading", SHADINGS);
        if (const json* v = member(e, "twoSidedLighting")) out.twoSidedLighting = boolean(*v, p + "/twoSidedLighting");
        if (const json* v = member(e, "localCameraLighting"))
            out.localCameraLighting = boolean(*v, p + "/localCameraLighting");
        if (const json* v = member(e, "perspectiveCorrection"))
            out.perspectiveCorrection = boolean(*v, p + "/perspectiveCorrection");
        return out;
    }

    Compositing compositing(const json& e, const std::string& p) const {
        object(e, p, {"blending", "blender", "logicOp", "alphaTest", "depthTest", "depthFunc", "depthWrite",
                      "depthOffset", "colorWriteMask", "stencil", "scissor"});
        Compositing out;
        if (const json* v = member(e, "blending")) out.blending = name<CM::Blending>(*v, p + "/blending", BLENDINGS);
        if (const json* v = member(e, "blender")) {
            const std::string bp = p + "/blender";
            object(*v, bp, {"srcColor", "dstColor", "srcAlpha", "dstAlpha", "colorEquation", "alphaEquation",
                            "constant"});
            BlenderSpec b;
            auto factor = [&](const char* key, bool source) -> std::optional<Blender::Factor> {
                const json* f = member(*v, key);
                if (!f) return std::nullopt;
                const auto x = name<Blender::Factor>(*f, pointer(bp, key), FACTORS);
                if (!source && x == Blender::SRC_ALPHA_SATURATE)
                    fail(pointer(bp, key), "SRC_ALPHA_SATURATE is a source factor only");
                return x;
            };
            b.srcColor = factor("srcColor", true);
            b.dstColor = factor("dstColor", false);
            b.srcAlpha = factor("srcAlpha", true);
            b.dstAlpha = factor("dstAlpha", false);
            if (const json* f = member(*v, "colorEquation"))
                b.colorEquation = name<Blender::Equation>(*f, bp + "/colorEquation", EQUATIONS);
            if (const json* f = member(*v, "alphaEquation"))
                b.alphaEquation = name<Blender::Equation>(*f, bp + "/alphaEquation", EQUATIONS);
            if (const json* f = member(*v, "constant")) b.constant = vec<4>(*f, bp + "/constant", 0.0, 1.0);
            out.blender = b;
        }
        if (const json* v = member(e, "logicOp")) out.logicOp = name<CM::LogicOp>(*v, p + "/logicOp", LOGIC_OPS);
        if (const json* v = member(e, "alphaTest")) {
            const std::string ap = p + "/alphaTest";
            object(*v, ap, {"func", "ref"});
            const json* f = member(*v, "func");
            const CM::CompareFunc func = f ? name<CM::CompareFunc>(*f, ap + "/func", DEPTH_FUNCS) : CM::GEQUAL;
            const json* r = member(*v, "ref");
            const float ref = r ? real(*r, ap + "/ref", 0.0, 1.0) : 0.0f;
            out.alphaTest = std::pair{func, ref};
        }
        if (const json* v = member(e, "depthTest")) out.depthTest = boolean(*v, p + "/depthTest");
        if (const json* v = member(e, "depthFunc")) out.depthFunc = name<CM::DepthFunc>(*v, p + "/depthFunc", DEPTH_FUNCS);
        if (const json* v = member(e, "depthWrite")) out.depthWrite = boolean(*v, p + "/depthWrite");
        if (const json* v = member(e, "depthOffset")) out.depthOffset = vec<2>(*v, p + "/depthOffset");
        if (const json* v = member(e, "colorWriteMask")) {
            const std::string cp = p + "/colorWriteMask";
            if (!v->is_array() || v->size() != 4) fail(cp, "must be an array of 4 booleans");
            std::array<bool, 4> m{};
            for (std::size_t i = 0; i < 4; ++i) m[i] = boolean((*v)[i], pointer(cp, i));
            out.colorWriteMask = m;
        }
        if (const json* v = member(e, "stencil")) {
            const std::string sp = p + "/stencil";
            object(*v, sp, {"front", "back"});
            out.stencil = true;
            if (const json* f = member(*v, "front")) out.stencilFront = stencilFace(*f, sp + "/front");
            if (const json* f = member(*v, "back")) out.stencilBack = stencilFace(*f, sp + "/back");
        }
        if (const json* v = member(e, "scissor")) out.scissor = rectangle(*v, p + "/scissor");
        return out;
    }

    StencilFace stencilFace(const json& e, const std::string& p) const {
        object(e, p, {"func", "ref", "valueMask", "writeMask", "fail", "depthFail", "depthPass"});
        StencilFace out;
        if (const json* v = member(e, "func")) out.func = name<Stencil::Func>(*v, p + "/func", STENCIL_FUNCS);
        if (const json* v = member(e, "ref")) out.ref = integer(*v, p + "/ref", 0, 255);
        if (const json* v = member(e, "valueMask")) out.valueMask = integer(*v, p + "/valueMask", 0, 255);
        if (const json* v = member(e, "writeMask")) out.writeMask = integer(*v, p + "/writeMask", 0, 255);
        if (const json* v = member(e, "fail")) out.fail = name<Stencil::Operation>(*v, p + "/fail", STENCIL_OPS);
        if (const json* v = member(e, "depthFail"))
            out.depthFail = name<Stencil::Operation>(*v, p + "/depthFail", STENCIL_OPS);
        if (const json* v = member(e, "depthPass"))
            out.depthPass = name<Stencil::Operation>(*v, p + "/depthPass", STENCIL_OPS);
        return out;
    }

    /// A glTF textureInfo inside the extension: the same checks as the core one.
    void textureInfo(const json& e, const std::string& p) const {
        object(e, p, {"index", "texCoord", "extensions", "extras"});
        const json* i = member(e, "index");
        if (!i) fail(p + "/index", "required property is missing");
        index(*i, p + "/index", "/textures", "texture");
        if (const json* v = member(e, "texCoord")) integer(*v, p + "/texCoord", 0);
        const json* ext = member(e, "extensions");
        if (!ext) return;
        if (!ext->is_object()) fail(p + "/extensions", "must be an object");
        if (const json* tt = member(*ext, "KHR_texture_transform")) {
            const std::string tp = p + "/extensions/KHR_texture_transform";
            object(*tt, tp, {"offset", "scale", "rotation", "texCoord", "extras"});
            if (const json* v = member(*tt, "offset")) vec<2>(*v, tp + "/offset");
            if (const json* v = member(*tt, "scale")) vec<2>(*v, tp + "/scale");
            if (const json* v = member(*tt, "rotation")) number(*v, tp + "/rotation");
            if (const json* v = member(*tt, "texCoord")) integer(*v, tp + "/texCoord", 0);
        }
    }

    CombineChannel channel(const json& e, const std::string& p, bool alpha) const {
        object(e, p, {"function", "sources", "operands", "scale"});
        CombineChannel out;
        if (const json* v = member(e, "function")) {
            out.function = name<TC::Function>(*v, p + "/function", COMBINE_FUNCTIONS);
            if (alpha && (*out.function == TC::DOT3_RGB || *out.function == TC::DOT3_RGBA))
                fail(p + "/function", "DOT3 functions combine colours only, not alpha");
        }
        auto list = [&](const char* key, auto& into, const auto& table) {
            const json* v = member(e, key);
            if (!v) return;
            const std::string lp = pointer(p, key);
            if (!v->is_array() || v->empty() || v->size() > 3) fail(lp, "must be an array of 1 to 3 names");
            for (std::size_t i = 0; i < v->size(); ++i)
                into.push_back(name<typename std::decay_t<decltype(into)>::value_type>((*v)[i], pointer(lp, i), table));
        };
        list("sources", out.sources, SOURCES);
        list("operands", out.operands, OPERANDS);
        if (alpha)
            for (std::size_t i = 0; i < out.operands.size(); ++i)
                if (out.operands[i] != TC::SRC_ALPHA && out.operands[i] != TC::ONE_MINUS_SRC_ALPHA)
                    fail(pointer(p, "operands", i), "an alpha operand must be SRC_ALPHA or ONE_MINUS_SRC_ALPHA");
        if (const json* v = member(e, "scale")) {
            out.scale = integer(*v, p + "/scale");
            if (*out.scale != 1 && *out.scale != 2 && *out.scale != 4) fail(p + "/scale", "must be 1, 2 or 4");
        }
        return out;
    }

    TextureUnit unit(const json& e, const std::string& p, const Document& d) const {
        object(e, p, {"texture", "cubeMap", "function", "blendColor", "coordinates", "matrix", "projector",
                      "bumpLight", "format"});
        TextureUnit out;
        out.path = p;
        const json* t = member(e, "texture");
        const json* c = member(e, "cubeMap");
        if ((t != nullptr) == (c != nullptr)) fail(p, "a texture unit needs exactly one of 'texture' and 'cubeMap'");
        if (t) {
            textureInfo(*t, p + "/texture");
            out.textureInfo = t;
        } else {
            const int i = integer(*c, p + "/cubeMap", 0);
            if (std::size_t(i) >= d.cubeMaps.size())
                fail(p + "/cubeMap", "cube map " + std::to_string(i) + " does not exist (the file has " +
                                         std::to_string(d.cubeMaps.size()) + ")");
            out.cubeMap = i;
        }
        if (const json* v = member(e, "function")) {
            const std::string fp = p + "/function";
            if (v->is_object()) {
                object(*v, fp, {"combine"});
                const json* cb = member(*v, "combine");
                if (!cb) fail(fp + "/combine", "required property is missing");
                object(*cb, fp + "/combine", {"rgb", "alpha"});
                out.combine = true;
                if (const json* r = member(*cb, "rgb")) out.rgb = channel(*r, fp + "/combine/rgb", false);
                if (const json* a = member(*cb, "alpha")) out.alpha = channel(*a, fp + "/combine/alpha", true);
            } else {
                out.function = name<Texture::Function>(*v, fp, FUNCTIONS);
            }
        }
        if (const json* v = member(e, "blendColor")) out.blendColor = vec<4>(*v, p + "/blendColor", 0.0, 1.0);
        if (const json* v = member(e, "coordinates"))
            out.coordinates = name<Texture::Coordinates>(*v, p + "/coordinates", COORDINATES);
        const json* matrix = member(e, "matrix");
        const json* projector = member(e, "projector");
        if (matrix && projector) fail(p + "/projector", "a unit has either 'matrix' or 'projector', not both");
        if (matrix) {
            const std::string mp = p + "/matrix";
            if (!matrix->is_array() || matrix->size() != 16) fail(mp, "must be an array of 16 numbers");
            glm::mat4 m;
            for (int i = 0; i < 16; ++i) m[i / 4][i % 4] = real((*matrix)[std::size_t(i)], pointer(mp, i));
            out.matrix = m; // column-major, as glm's m[column][row]
        }
        if (projector) out.projectorNode = nodeRef(*projector, p + "/projector", "camera");
        if (const json* v = member(e, "bumpLight")) out.bumpLightNode = nodeRef(*v, p + "/bumpLight", "light");
        if (const json* v = member(e, "format")) out.format = name<Image2D::Format>(*v, p + "/format", FORMATS);
        return out;
    }
};

} // namespace

Document parseM3gExtension(const Context& ctx) { return Parser(ctx).run(); }

const MaterialExt* materialExt(const Context& ctx, int m) {
    if (!ctx.m3g || m < 0) return nullptr;
    auto it = ctx.m3g->materials.find(m);
    return it == ctx.m3g->materials.end() ? nullptr : &it->second;
}

} // namespace tessera::loaders::gltf::m3g
