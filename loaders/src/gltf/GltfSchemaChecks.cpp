// Schema checks: the rules of the glTF 2.0 schema and spec that GltfValidate's
// reference and size checks do not cover, found refused by the Khronos
// glTF-Validator in the corpus (../shared/gltf-corpus) but accepted by the
// importer. Raw JSON, run at the end of the validate phase; each refusal is an
// ImportError at the JSON path the validator reports (its code in brackets):
//
//   names and extension objects of the wrong JSON type          [TYPE_MISMATCH]
//   asset.minVersion above asset.version   [ASSET_MIN_VERSION_GREATER_THAN_VERSION]
//   normalized FLOAT / UNSIGNED_INT accessors                 [ACCESSOR_NORMALIZED_INVALID]
//   byteOffset without bufferView, skin/weights without mesh  [UNSATISFIED_DEPENDENCY]
//   byteStride > byteLength, byteStride on an index view     [BUFFER_VIEW_*_BYTE_STRIDE]
//   a camera with both perspective and orthographic           [ONE_OF_MISMATCH]
//   attribute names, their index continuity, types      [MESH_PRIMITIVE_INVALID_ATTRIBUTE,
//       _INDEXED_SEMANTIC_CONTINUITY, _ATTRIBUTES_ACCESSOR_UNSIGNED_INT, _INVALID_FORMAT]
//   matrix together with TRS, a matrix that is no TRS   [NODE_MATRIX_TRS, NODE_MATRIX_NON_TRS]
//   non-unit node rotations                                   [ROTATION_NON_UNIT]
//   references of skins, animations, morph targets            [UNRESOLVED_REFERENCE]
//   negative KHR_materials_emissive_strength                  [VALUE_NOT_IN_RANGE]
//   a material's texCoord set the primitive lacks             [MESH_PRIMITIVE_TOO_FEW_TEXCOORDS]
//   KHR_lights_punctual without lights                        [UNDEFINED_PROPERTY]
// What the corpus test tolerates instead (empty arrays, undeclared extensions, …)
// is listed with reasons in tests/loaders/CorpusRun.h.
#include "GltfContext.h"

#include <cmath>
#include <map>
#include <set>

namespace tessera::loaders::gltf {

namespace {

/// |length − 1| above this is not a unit quaternion (glTF-Validator's unitLengthThresholdVec4).
constexpr double UNIT_QUATERNION_TOLERANCE = 0.00769;

class SchemaChecker {
public:
    explicit SchemaChecker(Context& c) : ctx(c), d(c.doc) {}

    void run() {
        types("", d);
        asset();
        accessors();
        bufferViews();
        cameras();
        meshes();
        nodes();
        references();
        emissiveStrength();
        lightsRoot();
    }

private:
    Context& ctx;
    const json& d;

    const json& array(const char* key) const {
        static const json empty = json::array();
        auto it = d.find(key);
        return it != d.end() && it->is_array() ? *it : empty; // GltfValidate has checked the shape
    }
    std::size_t count(const char* key) const { return array(key).size(); }
    static const json* member(const json& o, const char* key) {
        if (!o.is_object()) return nullptr;
        auto it = o.find(key);
        return it == o.end() ? nullptr : &*it;
    }
    void reference(const json& o, const char* key, const std::string& path, const char* target) const {
        const json* v = member(o, key);
        if (!v) return;
        referenceValue(*v, pointer(path, key), target);
    }
    void referenceValue(const json& v, const std::string& p, const char* target) const {
        const bool ok = v.is_number_unsigned() && v.get<std::uint64_t>() < count(target);
        if (!ok) ctx.fail(Kind::Malformed, p, "unresolved reference " + v.dump() + " into /" + target);
    }

    /// Every object's "name" is a string and every "extensions" member an object, anywhere.
    void types(const std::string& path, const json& v) const {
        if (v.is_object()) {
            for (auto it = v.begin(); it != v.end(); ++it) {
                const std::string p = pointer(path, it.key());
                if (it.key() == "name" && !path.empty() && !it.value().is_string())
                    ctx.fail(Kind::Malformed, p, "must be a string");
                if (it.key() == "extensions" && it.value().is_object()) {
                    // An extension's own contents follow its own rules: only its shape is checked.
                    for (auto e = it.value().begin(); e != it.value().end(); ++e)
                        if (!e.value().is_object())
                            ctx.fail(Kind::Malformed, pointer(p, e.key()), "an extension must be an object");
                    continue;
                }
                if (it.key() != "extras") types(p, it.value());
            }
        } else if (v.is_array()) {
            for (std::size_t i = 0; i < v.size(); ++i) types(pointer(path, i), v[i]);
        }
    }

    static bool parseVersion(const std::string& s, int& major, int& minor) {
        const auto dot = s.find('.');
        if (dot == std::string::npos || dot == 0 || dot + 1 == s.size()) return false;
        for (std::size_t i = 0; i < s.size(); ++i)
            if (i != dot && !std::isdigit(static_cast<unsigned char>(s[i]))) return false;
        if (s.size() > 12) return false;
        major = std::stoi(s.substr(0, dot));
        minor = std::stoi(s.substr(dot + 1));
        return true;
    }

    void asset() const {
        const json* a = member(d, "asset");
        const json* min = a ? member(*a, "minVersion") : nullptr;
        const json* version = a ? member(*a, "version") : nullptr;
        if (!min || !version || !min->is_string() || !version->is_string()) return;
        int vM = 0, vm = 0, mM = 0, mm = 0;
        if (!parseVersion(version->get<std::string>(), vM, vm) || !parseVersion(min->get<std::string>(), mM, mm))
            return;
        if (mM > vM || (mM == vM && mm > vm))
            ctx.fail(Kind::Malformed, "/asset/minVersion",
                     "minVersion " + min->get<std::string>() + " is greater than version " +
                         version->get<std::string>());
    }

    void accessors() const {
        const json& a = array("accessors");
        for (std::size_t i = 0; i < a.size(); ++i) {
            const std::string p = pointer("/accessors", i);
            const json* norm = member(a[i], "normalized");
            const json* ct = member(a[i], "componentType");
            if (norm && norm->is_boolean() && norm->get<bool>() && ct && ct->is_number_integer()) {
                const auto t = ct->get<std::int64_t>();
                if (t == 5126 || t == 5125)
                    ctx.fail(Kind::Malformed, p + "/normalized",
                             "only BYTE, UNSIGNED_BYTE, SHORT and UNSIGNED_SHORT accessors can be normalized");
            }
            if (member(a[i], "byteOffset") && !member(a[i], "bufferView"))
                ctx.fail(Kind::Malformed, p + "/byteOffset", "byteOffset needs a bufferView");
        }
    }

    void bufferViews() const {
        const json& a = array("bufferViews");
        for (std::size_t i = 0; i < a.size(); ++i) {
            const std::string p = pointer("/bufferViews", i);
            const json* stride = member(a[i], "byteStride");
            if (!stride || !stride->is_number()) continue;
            const json* length = member(a[i], "byteLength");
            if (length && length->is_number() && stride->get<double>() > length->get<double>())
                ctx.fail(Kind::Malformed, p + "/byteStride",
                         "byteStride " + stride->dump() + " is greater than byteLength " + length->dump());
            const json* target = member(a[i], "target");
            if (target && target->is_number_integer() && target->get<std::int64_t>() == 34963)
                ctx.fail(Kind::Malformed, p + "/byteStride",
                         "an ELEMENT_ARRAY_BUFFER (index) view cannot have a byteStride");
        }
    }

    void cameras() const {
        const json& a = array("cameras");
        for (std::size_t i = 0; i < a.size(); ++i)
            if (member(a[i], "perspective") && member(a[i], "orthographic"))
                ctx.fail(Kind::Malformed, pointer("/cameras", i),
                         "has both perspective and orthographic; exactly one is allowed");
    }

    /// POSITION, NORMAL, TANGENT, TEXCOORD_n, COLOR_n, JOINTS_n, WEIGHTS_n (n without
    /// leading zeros), or an application-specific name starting with '_'. Returns the
    /// indexed prefix and n through the out-parameters ("" for the others).
    static bool validAttribute(const std::string& name, std::string& prefix, long& n) {
        prefix.clear();
        if (name == "POSITION" || name == "NORMAL" || name == "TANGENT") return true;
        if (!name.empty() && name[0] == '_') return true;
        for (const char* p : {"TEXCOORD_", "COLOR_", "JOINTS_", "WEIGHTS_"}) {
            const std::string s(p);
            if (name.rfind(s, 0) != 0) continue;
            const std::string digits = name.substr(s.size());
            if (digits.empty() || digits.size() > 6 || (digits.size() > 1 && digits[0] == '0')) return false;
            for (char c : digits)
                if (!std::isdigit(static_cast<unsigned char>(c))) return false;
            prefix = s.substr(0, s.size() - 1);
            n = std::stol(digits);
            return true;
        }
        return false;
    }

    static const char* requiredType(const std::string& semantic) {
        if (semantic == "POSITION" || semantic == "NORMAL") return "VEC3";
        if (semantic == "TANGENT") return "VEC4";
        if (semantic.rfind("TEXCOORD_", 0) == 0) return "VEC2";
        if (semantic.rfind("JOINTS_", 0) == 0 || semantic.rfind("WEIGHTS_", 0) == 0) return "VEC4";
        return nullptr; // COLOR_n is VEC3 or VEC4, checked below; custom ones anything
    }

    void meshes() const {
        const json& accessors = array("accessors");
        const json& a = array("meshes");
        for (std::size_t m = 0; m < a.size(); ++m) {
            const json* prims = member(a[m], "primitives");
            if (!prims || !prims->is_array()) continue;
            for (std::size_t k = 0; k < prims->size(); ++k) {
                const std::string p = pointer("/meshes", m, "primitives", k);
                const json* attrs = member((*prims)[k], "attributes");
                if (!attrs || !attrs->is_object()) continue;
                std::map<std::string, std::set<long>> indexed;
                for (auto it = attrs->begin(); it != attrs->end(); ++it) {
                    const std::string ap = pointer(p + "/attributes", it.key());
                    std::string prefix;
                    long n = 0;
                    if (!validAttribute(it.key(), prefix, n))
                        ctx.fail(Kind::Malformed, ap, "invalid attribute name '" + it.key() + "'");
                    if (!prefix.empty()) indexed[prefix].insert(n);
                    if (!it.value().is_number_unsigned()) continue;
                    const json& acc = accessors[std::size_t(it.value().get<std::uint64_t>())];
                    const json* ct = member(acc, "componentType");
                    const json* type = member(acc, "type");
                    if (ct && ct->is_number_integer() && ct->get<std::int64_t>() == 5125)
                        ctx.fail(Kind::Malformed, ap, "vertex attributes cannot be UNSIGNED_INT");
                    if (!type || !type->is_string() || it.key()[0] == '_') continue;
                    const std::string t = type->get<std::string>();
                    const char* want = requiredType(it.key());
                    const bool colour = prefix == "COLOR";
                    if ((want && t != want) || (colour && t != "VEC3" && t != "VEC4"))
                        ctx.fail(Kind::Malformed, ap,
                                 "accessor type " + t + " is not allowed for " + it.key() + " (must be " +
                                     (colour ? std::string("VEC3 or VEC4") : std::string(want)) + ")");
                }
                for (const auto& [prefix, set] : indexed)
                    if (*set.rbegin() != long(set.size()) - 1)
                        ctx.fail(Kind::Malformed, p + "/attributes",
                                 prefix + "_n attributes must be numbered from 0 without gaps");
                texCoordSets((*prims)[k], indexed.count("TEXCOORD") ? indexed["TEXCOORD"].size() : 0, p);
                if (const json* targets = member((*prims)[k], "targets"); targets && targets->is_array())
                    for (std::size_t t = 0; t < targets->size(); ++t) {
                        if (!(*targets)[t].is_object()) continue;
                        for (auto it = (*targets)[t].begin(); it != (*targets)[t].end(); ++it) {
                            const std::string tp = pointer(p, "targets", t, it.key());
                            std::string prefix;
                            long n = 0;
                            if (!validAttribute(it.key(), prefix, n))
                                ctx.fail(Kind::Malformed, tp, "invalid attribute name '" + it.key() + "'");
                            referenceValue(it.value(), tp, "accessors");
                        }
                    }
            }
        }
    }

    /// Every texture of the primitive's material reads a TEXCOORD_n the primitive has.
    void texCoordSets(const json& prim, std::size_t sets, const std::string& p) const {
        const json* mi = member(prim, "material");
        if (!mi || !mi->is_number_unsigned()) return;
        const json& mat = array("materials")[std::size_t(mi->get<std::uint64_t>())];
        auto check = [&](const json* info) {
            if (!info || !info->is_object()) return;
            std::uint64_t set = 0;
            if (const json* t = member(*info, "texCoord"); t && t->is_number_unsigned()) set = t->get<std::uint64_t>();
            if (const json* ext = member(*info, "extensions"))
                if (const json* tt = member(*ext, "KHR_texture_transform"))
                    if (const json* t = member(*tt, "texCoord"); t && t->is_number_unsigned())
                        set = t->get<std::uint64_t>();
            if (set >= sets)
                ctx.fail(Kind::Malformed, p + "/material",
                         "the material reads TEXCOORD_" + std::to_string(set) + ", the primitive has " +
                             std::to_string(sets) + " texture coordinate set(s)");
        };
        if (const json* pbr = member(mat, "pbrMetallicRoughness")) {
            check(member(*pbr, "baseColorTexture"));
            check(member(*pbr, "metallicRoughnessTexture"));
        }
        for (const char* key : {"normalTexture", "occlusionTexture", "emissiveTexture"}) check(member(mat, key));
    }

    void nodes() const {
        const json& a = array("nodes");
        for (std::size_t i = 0; i < a.size(); ++i) {
            const std::string p = pointer("/nodes", i);
            const json& n = a[i];
            const json* matrix = member(n, "matrix");
            if (matrix && (member(n, "translation") || member(n, "rotation") || member(n, "scale")))
                ctx.fail(Kind::Malformed, p, "has both matrix and translation/rotation/scale");
            if (matrix && matrix->is_array() && matrix->size() == 16) {
                // Column-major: elements 3, 7, 11 and 15 are the bottom row, (0, 0, 0, 1) for
                // any TRS; a singular upper 3×3 has no rotation/scale either.
                double m[16];
                for (int k = 0; k < 16; ++k) m[k] = (*matrix)[std::size_t(k)].get<double>();
                const double det = m[0] * (m[5] * m[10] - m[9] * m[6]) - m[4] * (m[1] * m[10] - m[9] * m[2]) +
                                   m[8] * (m[1] * m[6] - m[5] * m[2]);
                if (m[3] != 0.0 || m[7] != 0.0 || m[11] != 0.0 || m[15] != 1.0 || det == 0.0)
                    ctx.fail(Kind::Malformed, p + "/matrix", "the matrix cannot be decomposed to TRS");
            }
            if (const json* r = member(n, "rotation"); r && r->is_array() && r->size() == 4) {
                double s = 0.0;
                for (const auto& c : *r) s += c.get<double>() * c.get<double>();
                if (std::fabs(std::sqrt(s) - 1.0) > UNIT_QUATERNION_TOLERANCE)
                    ctx.fail(Kind::Malformed, p + "/rotation",
                             "is not a unit quaternion (length " + std::to_string(std::sqrt(s)) + ")");
            }
            if (member(n, "skin") && !member(n, "mesh"))
                ctx.fail(Kind::Malformed, p + "/skin", "a skin needs the node to have a mesh");
            if (member(n, "weights") && !member(n, "mesh"))
                ctx.fail(Kind::Malformed, p + "/weights", "weights need the node to have a mesh");
        }
    }

    /// References the importer does not follow yet but must never dangle.
    void references() const {
        const json& skins = array("skins");
        for (std::size_t i = 0; i < skins.size(); ++i) {
            const std::string p = pointer("/skins", i);
            reference(skins[i], "inverseBindMatrices", p, "accessors");
            reference(skins[i], "skeleton", p, "nodes");
            if (const json* j = member(skins[i], "joints"); j && j->is_array())
                for (std::size_t k = 0; k < j->size(); ++k) referenceValue((*j)[k], pointer(p, "joints", k), "nodes");
        }
        const json& animations = array("animations");
        for (std::size_t i = 0; i < animations.size(); ++i) {
            const std::string p = pointer("/animations", i);
            const json* samplers = member(animations[i], "samplers");
            const std::size_t samplerCount = samplers && samplers->is_array() ? samplers->size() : 0;
            for (std::size_t s = 0; s < samplerCount; ++s) {
                reference((*samplers)[s], "input", pointer(p, "samplers", s), "accessors");
                reference((*samplers)[s], "output", pointer(p, "samplers", s), "accessors");
            }
            const json* channels = member(animations[i], "channels");
            if (!channels || !channels->is_array()) continue;
            for (std::size_t c = 0; c < channels->size(); ++c) {
                const std::string cp = pointer(p, "channels", c);
                const json* s = member((*channels)[c], "sampler");
                if (s && !(s->is_number_unsigned() && s->get<std::uint64_t>() < samplerCount))
                    ctx.fail(Kind::Malformed, cp + "/sampler",
                             "unresolved reference " + s->dump() + " into the animation's samplers");
                if (const json* t = member((*channels)[c], "target")) reference(*t, "node", cp + "/target", "nodes");
            }
        }
    }

    void lightsRoot() const {
        const json* ext = member(d, "extensions");
        const json* lp = ext ? member(*ext, "KHR_lights_punctual") : nullptr;
        if (lp && !member(*lp, "lights"))
            ctx.fail(Kind::Malformed, "/extensions/KHR_lights_punctual", "required property 'lights' is missing");
    }

    void emissiveStrength() const {
        const json& a = array("materials");
        for (std::size_t i = 0; i < a.size(); ++i) {
            const json* ext = member(a[i], "extensions");
            const json* es = ext ? member(*ext, "KHR_materials_emissive_strength") : nullptr;
            const json* v = es ? member(*es, "emissiveStrength") : nullptr;
            if (v && v->is_number() && v->get<double>() < 0.0)
                ctx.fail(Kind::Malformed,
                         pointer("/materials", i, "extensions", "KHR_materials_emissive_strength", "emissiveStrength"),
                         "must be ≥ 0, is " + v->dump());
        }
    }
};

} // namespace

void checkSchema(Context& ctx) { SchemaChecker(ctx).run(); }

} // namespace tessera::loaders::gltf
