// AnimationPointer: see AnimationPointer.h. The pointer is parsed as RFC 6901
// says (tokens after each '/', "~1" → '/', "~0" → '~'; any other '~' is an
// error), then matched against the property templates of the glTF 2.0 Asset
// Object Model that the engine has a track property for.
#include "AnimationPointer.h"

#include "JsonChecks.h"
#include "MorphBuilder.h"

#include <engine/AnimationTrack.h>
#include <engine/Material.h>


namespace tessera::loaders::gltf {

namespace {

enum class Prop { None, Translation, Rotation, Scale, Weights, Visible, BaseColor, Emissive,
                  LightColor, LightIntensity, SpotAngle, Yfov, Znear, Zfar };

/// What a pointer names: a property of object `index` of `collection`.
struct Target {
    Prop prop = Prop::None;
    const char* collection = ""; ///< "node", "material", "light", "camera" (for messages)
    std::string indexToken;
    std::int64_t index = -1;
};

const float DEGREES_PER_RADIAN = 57.295779513082323f;

bool tokens(const std::string& pointer, std::vector<std::string>& out) {
    if (pointer.empty()) return true; // the whole document: well formed, not animatable
    if (pointer[0] != '/') return false;
    std::string t;
    for (std::size_t i = 1; i <= pointer.size(); ++i) {
        if (i == pointer.size() || pointer[i] == '/') {
            out.push_back(t);
            t.clear();
        } else if (pointer[i] == '~') {
            if (i + 1 >= pointer.size() || (pointer[i + 1] != '0' && pointer[i + 1] != '1')) return false;
            t += pointer[i + 1] == '0' ? '~' : '/';
            ++i;
        } else {
            t += pointer[i];
        }
    }
    return true;
}

Target classify(const std::vector<std::string>& t) {
    Target r;
    const std::size_t n = t.size();
    if (n >= 3 && t[0] == "nodes") {
        r.collection = "node";
        r.indexToken = t[1];
        if (n == 3 && t[2] == "translation") r.prop = Prop::Translation;
        if (n == 3 && t[2] == "rotation") r.prop = Prop::Rotation;
        if (n == 3 && t[2] == "scale") r.prop = Prop::Scale;
        if (n == 3 && t[2] == "weights") r.prop = Prop::Weights;
        if (n == 5 && t[2] == "extensions" && t[3] == "KHR_node_visibility" && t[4] == "visible")
            r.prop = Prop::Visible;
    } else if (n >= 3 && t[0] == "materials") {
        r.collection = "material";
        r.indexToken = t[1];
        if (n == 4 && t[2] == "pbrMetallicRoughness" && t[3] == "baseColorFactor") r.prop = Prop::BaseColor;
        if (n == 3 && t[2] == "emissiveFactor") r.prop = Prop::Emissive;
    } else if (n >= 5 && t[0] == "extensions" && t[1] == "KHR_lights_punctual" && t[2] == "lights") {
        r.collection = "light";
        r.indexToken = t[3];
        if (n == 5 && t[4] == "color") r.prop = Prop::LightColor;
        if (n == 5 && t[4] == "intensity") r.prop = Prop::LightIntensity;
        if (n == 6 && t[4] == "spot" && t[5] == "outerConeAngle") r.prop = Prop::SpotAngle;
    } else if (n >= 3 && t[0] == "cameras") {
        r.collection = "camera";
        r.indexToken = t[1];
        if (n == 4 && t[2] == "perspective" && t[3] == "yfov") r.prop = Prop::Yfov;
        if (n == 4 && t[2] == "perspective" && t[3] == "znear") r.prop = Prop::Znear;
        if (n == 4 && t[2] == "perspective" && t[3] == "zfar") r.prop = Prop::Zfar;
    }
    return r;
}

const char* accessorType(Prop p) {
    switch (p) {
    case Prop::Translation: case Prop::Scale: case Prop::Emissive: case Prop::LightColor: return "VEC3";
    case Prop::Rotation: case Prop::BaseColor: return "VEC4";
    default: return "SCALAR";
    }
}

const json* member(const json* o, const char* key) {
    return o && o->is_object() ? checks::member(*o, key) : nullptr;
}

const json* lightsArray(const Context& ctx) {
    const json* l = member(member(member(&ctx.doc, "extensions"), "KHR_lights_punctual"), "lights");
    return l && l->is_array() ? l : nullptr;
}

/// The pointer string of a "pointer" channel (validated), and the JSON path of it.
std::string pointerOf(const json& channel) {
    return channel["target"]["extensions"]["KHR_animation_pointer"]["pointer"].get<std::string>();
}

float floatOr(const json* o, const char* key, float fallback) {
    const json* v = member(o, key);
    return v && v->is_number() ? v->get<float>() : fallback;
}

} // namespace

void validatePointerChannel(Context& ctx, const json& channel, const std::string& cp, const json& sampler,
                            const std::string& sp) {
    const json& target = channel["target"];
    const std::string tp = cp + "/target";
    if (checks::member(target, "node"))
        ctx.fail(Kind::Malformed, tp + "/node", "must not be set when path is \"pointer\" (KHR_animation_pointer)");
    const std::string ep = tp + "/extensions/KHR_animation_pointer";
    const json* ext = member(member(&target, "extensions"), "KHR_animation_pointer");
    if (!ext) {
        // Without the extension "pointer" is just a path glTF does not define: the
        // validator warns (VALUE_NOT_IN_LIST), and so do we; the builder skips it.
        ctx.warn(tp + "/path", "target path \"pointer\" without a KHR_animation_pointer object; ignored");
        return;
    }
    if (!ext->is_object()) ctx.fail(Kind::Malformed, ep, "must be an object");
    const std::string pp = ep + "/pointer";
    const json* pv = checks::member(*ext, "pointer");
    if (!pv) ctx.fail(Kind::Malformed, pp, "required property is missing");
    if (!pv->is_string()) ctx.fail(Kind::Malformed, pp, "must be a string");
    const std::string ptr = pv->get<std::string>();
    std::vector<std::string> t;
    if (!tokens(ptr, t))
        ctx.fail(Kind::Malformed, pp,
                 "'" + ptr + "' is not a JSON pointer (RFC 6901: '/' before each token, '~' only in ~0 and ~1)");
    const Target target_ = classify(t);
    if (target_.prop == Prop::None) return; // warned about when building

    // The object: an array index (RFC 6901: digits without leading zeros) in range.
    const std::string& it = target_.indexToken;
    const bool digits = !it.empty() && it.size() <= 15 && it.find_first_not_of("0123456789") == std::string::npos &&
                        (it == "0" || it[0] != '0');
    if (!digits)
        ctx.fail(Kind::Malformed, pp, "'" + ptr + "': '" + it + "' is not a " + target_.collection + " index");
    const std::int64_t index = std::stoll(it);
    const json* array = target_.prop == Prop::LightColor || target_.prop == Prop::LightIntensity ||
                                target_.prop == Prop::SpotAngle
                            ? lightsArray(ctx)
                            : &checks::root(ctx, target_.collection == std::string("node")       ? "nodes"
                                                 : target_.collection == std::string("material") ? "materials"
                                                                                                  : "cameras");
    const std::size_t count = array ? array->size() : 0;
    if (std::uint64_t(index) >= count)
        ctx.fail(Kind::Malformed, pp,
                 "'" + ptr + "': " + target_.collection + " " + it + " does not exist (the file has " +
                     std::to_string(count) + ")");
    const json& object = (*array)[std::size_t(index)];

    // The property must be defined (KHR_animation_pointer: present, or defaulted in a present object).
    std::size_t perKey = 1;
    const auto undefined = [&](const std::string& why) {
        ctx.fail(Kind::Malformed, pp, "'" + ptr + "' is not defined in the asset: " + why);
    };
    switch (target_.prop) {
    case Prop::Weights: {
        const json* mesh = member(&object, "mesh");
        perKey = mesh && mesh->is_number_integer() ? morphTargetCount(ctx, mesh->get<int>()) : 0;
        if (perKey == 0) undefined("node " + it + " has no morph targets");
        break;
    }
    case Prop::SpotAngle: {
        const json* type = member(&object, "type");
        if (!type || *type != "spot") undefined("light " + it + " is not a spot light");
        break;
    }
    case Prop::Yfov: case Prop::Znear: case Prop::Zfar: {
        const json* type = member(&object, "type");
        const json* persp = member(&object, "perspective");
        if (!type || *type != "perspective" || !persp) undefined("camera " + it + " is not perspective");
        if (target_.prop == Prop::Zfar && !member(persp, "zfar"))
            undefined("camera " + it + " has no zfar (an infinite projection)");
        break;
    }
    default: break;
    }

    // The output accessor: the property's type; bool: UNSIGNED_BYTE and STEP.
    const std::int64_t in = sampler["input"].get<std::int64_t>(), out = sampler["output"].get<std::int64_t>();
    const auto shape = checks::accessorShape(ctx, out);
    const std::string interpolation =
        sampler.contains("interpolation") ? sampler["interpolation"].get<std::string>() : "LINEAR";
    const bool isBool = target_.prop == Prop::Visible;
    const std::int64_t ct = shape.componentType;
    const bool componentOk = isBool ? ct == 5121 : (ct == 5126 || (ct >= 5120 && ct <= 5123));
    if (shape.type != accessorType(target_.prop) || !componentOk)
        ctx.fail(Kind::Malformed, sp + "/output",
                 "accessor " + std::to_string(out) + " is " + shape.type + " of componentType " + std::to_string(ct) +
                     ", pointer '" + ptr + "' needs " + accessorType(target_.prop) +
                     (isBool ? " UNSIGNED_BYTE (a bool)" : " of a float or integer componentType"));
    if (isBool && interpolation != "STEP")
        ctx.fail(Kind::Malformed, sp + "/interpolation",
                 "pointer '" + ptr + "' animates a bool, which needs STEP, not " + interpolation);
    const bool cubic = interpolation == "CUBICSPLINE";
    const std::int64_t inCount = checks::accessorShape(ctx, in).count;
    const std::int64_t expected = inCount * std::int64_t(perKey) * (cubic ? 3 : 1);
    if (shape.count != expected)
        ctx.fail(Kind::Malformed, sp + "/output",
                 "accessor " + std::to_string(out) + " has " + std::to_string(shape.count) + " elements, pointer '" +
                     ptr + "' needs " + std::to_string(expected) + " (input count " + std::to_string(inCount) +
                     (cubic ? " × 3 for CUBICSPLINE" : "") +
                     (perKey > 1 ? " × " + std::to_string(perKey) + " morph targets" : "") + ")");
}

PointerChannel pointerChannel(Context& ctx, const SceneObjects& objects, const json& channel,
                              const std::string& cp) {
    using P = AnimationTrack::Property;
    const std::string ptr = pointerOf(channel);
    const std::string pp = cp + "/target/extensions/KHR_animation_pointer/pointer";
    std::vector<std::string> t;
    tokens(ptr, t);
    const Target target = classify(t);
    PointerChannel out;
    out.key = {-1, ptr};
    if (target.prop == Prop::None) {
        ctx.warn(pp, "animation pointer '" + ptr + "' is not a property the loader animates; ignored");
        return out;
    }
    const int index = std::stoi(target.indexToken);
    const std::size_t i = std::size_t(index);
    auto bind = [&](int property, const auto& targets, ValueMap map = {}) {
        PointerBinding b;
        b.property = property;
        b.targets.assign(targets.begin(), targets.end());
        b.map = map;
        if (!b.targets.empty()) out.bindings.push_back(std::move(b));
    };
    auto slice = [](int first, int count, float scale = 1.0f, float offset = 0.0f) {
        ValueMap m;
        m.first = first;
        m.count = count;
        m.scale = glm::vec4(scale);
        m.offset = glm::vec4(offset);
        return m;
    };

    switch (target.prop) {
    case Prop::Translation: case Prop::Rotation: case Prop::Scale: {
        const char* path = target.prop == Prop::Translation ? "translation"
                           : target.prop == Prop::Rotation  ? "rotation"
                                                            : "scale";
        out.key = {index, path}; // the same property as a plain channel on the node
        if (objects.hasMatrix[i]) {
            ctx.warn(pp, "node " + target.indexToken + " has a matrix, which glTF does not animate; ignored");
            return out;
        }
        bind(target.prop == Prop::Translation ? P::TRANSLATION
             : target.prop == Prop::Rotation  ? P::ORIENTATION
                                              : P::SCALE,
             objects.nodes[i]);
        break;
    }
    case Prop::Weights:
        out.key = {index, "weights"};
        bind(P::MORPH_WEIGHTS, objects.morphs[i]);
        for (auto& b : out.bindings) b.node = index;
        break;
    case Prop::Visible: {
        ValueMap m;
        m.boolean = true;
        bind(P::VISIBILITY, objects.nodes[i], m);
        break;
    }
    case Prop::BaseColor: case Prop::Emissive: {
        const auto& materials = SceneObjects::at(objects.materials, i);
        if (materials.empty() && !SceneObjects::at(objects.appearances, i).empty())
            ctx.warn(pp, "material " + target.indexToken + " is unlit (no Material to animate); ignored");
        const json& m = ctx.doc["materials"][i];
        if (target.prop == Prop::Emissive) {
            const float strength = floatOr(member(member(&m, "extensions"), "KHR_materials_emissive_strength"),
                                           "emissiveStrength", 1.0f);
            bind(P::EMISSIVE_COLOR, materials, slice(0, 3, strength));
            break;
        }
        // GLTF-MAPPING.md §1: everything the default mapping derives from baseColorFactor.
        const json* pbr = member(&m, "pbrMetallicRoughness");
        const float metallic = floatOr(pbr, "metallicFactor", 1.0f), roughness = floatOr(pbr, "roughnessFactor", 1.0f);
        bind(P::DIFFUSE_COLOR, materials, slice(0, 3));
        bind(P::ALPHA, materials, slice(3, 1));
        bind(P::AMBIENT_COLOR, materials, slice(0, 3));
        bind(P::SPECULAR_COLOR, materials,
             slice(0, 3, metallic * (1.0f - roughness), 0.04f * (1.0f - metallic) * (1.0f - roughness)));
        for (Material* mat : materials)
            if (mat->isVertexColorTrackingEnabled()) {
                ctx.warn(pp, "material " + target.indexToken +
                                 " is used with COLOR_0, which holds its base colour there; those primitives "
                                 "do not follow the animation");
                break;
            }
        break;
    }
    case Prop::LightColor: bind(P::COLOR, SceneObjects::at(objects.lights, i)); break;
    case Prop::LightIntensity: bind(P::INTENSITY, SceneObjects::at(objects.lights, i)); break;
    case Prop::SpotAngle:
        bind(P::SPOT_ANGLE, SceneObjects::at(objects.lights, i), slice(0, 1, DEGREES_PER_RADIAN));
        break;
    case Prop::Yfov:
        bind(P::FIELD_OF_VIEW, SceneObjects::at(objects.cameras, i), slice(0, 1, DEGREES_PER_RADIAN));
        break;
    case Prop::Znear: bind(P::NEAR_DISTANCE, SceneObjects::at(objects.cameras, i)); break;
    case Prop::Zfar: bind(P::FAR_DISTANCE, SceneObjects::at(objects.cameras, i)); break;
    case Prop::None: break;
    }
    return out;
}

} // namespace tessera::loaders::gltf
