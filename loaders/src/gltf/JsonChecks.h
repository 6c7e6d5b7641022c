// JsonChecks: typed reads of the raw glTF JSON that fail with the JSON path, for
// the validators of skins, morph targets and animations (SkinBuilder.cpp,
// MorphBuilder.cpp, AnimationBuilder.cpp). They run at the end of the validate
// phase, so the root arrays and the accessors are already known to be well formed.
#pragma once

#include "GltfContext.h"

#include <cmath>
#include <cstdint>
#include <string>

namespace tessera::loaders::gltf::checks {

inline const json* member(const json& o, const char* key) {
    auto it = o.find(key);
    return it == o.end() ? nullptr : &*it;
}

/// The root array `key`, or an empty one (GltfValidate checked its shape when it knows it).
inline const json& root(const Context& ctx, const char* key) {
    static const json empty = json::array();
    const json* a = member(ctx.doc, key);
    if (!a) return empty;
    if (!a->is_array()) ctx.fail(Kind::Malformed, pointer("", key), "must be an array");
    return *a;
}

/// o[key] as an array of objects (absent: nullptr unless required).
inline const json* objects(const Context& ctx, const json& o, const char* key, const std::string& path,
                           bool required) {
    const json* a = member(o, key);
    const std::string p = pointer(path, key);
    if (!a) {
        if (required) ctx.fail(Kind::Malformed, p, "required property is missing");
        return nullptr;
    }
    if (!a->is_array() || (required && a->empty()))
        ctx.fail(Kind::Malformed, p, required ? "must be a non-empty array" : "must be an array");
    for (std::size_t i = 0; i < a->size(); ++i)
        if (!(*a)[i].is_object()) ctx.fail(Kind::Malformed, pointer(p, i), "must be an object");
    return a;
}

/// A JSON value that must be an index below `count`; `what` names the array ("node").
inline std::int64_t index(const Context& ctx, const json& v, const std::string& p, std::size_t count,
                          const char* what) {
    const bool integral = v.is_number_integer() ||
                          (v.is_number_float() && std::floor(v.get<double>()) == v.get<double>() &&
                           std::fabs(v.get<double>()) < 9.0e15);
    if (!integral || v.get<double>() < 0.0) ctx.fail(Kind::Malformed, p, "must be a non-negative integer");
    const auto i = v.get<std::int64_t>();
    if (std::uint64_t(i) >= count)
        ctx.fail(Kind::Malformed, p,
                 std::string(what) + " " + std::to_string(i) + " does not exist (the file has " +
                     std::to_string(count) + ")");
    return i;
}

/// o[key] as an index into the root array `target` (-1 when absent and not required).
inline std::int64_t indexMember(const Context& ctx, const json& o, const char* key, const std::string& path,
                                const char* target, const char* what, bool required) {
    const json* v = member(o, key);
    if (!v) {
        if (required) ctx.fail(Kind::Malformed, pointer(path, key), "required property is missing");
        return -1;
    }
    return index(ctx, *v, pointer(path, key), root(ctx, target).size(), what);
}

/// What the validator knows of accessor `i` (already checked by GltfValidate).
struct AccessorShape {
    std::string type;
    std::int64_t componentType = 0;
    bool normalized = false;
    std::int64_t count = 0;
};
inline AccessorShape accessorShape(const Context& ctx, std::int64_t i) {
    const json& a = root(ctx, "accessors")[std::size_t(i)];
    AccessorShape s;
    s.type = a["type"].get<std::string>();
    s.componentType = a["componentType"].get<std::int64_t>();
    s.normalized = a.contains("normalized") && a["normalized"].get<bool>();
    s.count = a["count"].get<std::int64_t>();
    return s;
}

} // namespace tessera::loaders::gltf::checks
