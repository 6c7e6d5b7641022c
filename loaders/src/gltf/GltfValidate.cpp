// Validate phase: the checks that must name a JSON path, made on the raw JSON
// before tinygltf sees the file (tinygltf's messages carry no path) and before
// anything is allocated from what the file claims: the required structure,
// every index reference, accessor ⊂ bufferView ⊂ buffer ⊂ actual data, URIs
// (confinement, existence, sizes), component types and types, counts, the node
// hierarchy (cycles, several parents, depth) and extensionsRequired.
// Values that only matter when building (attribute counts, index values) are
// checked by SceneBuilder and AccessorReader.
#include "AnimationBuilder.h"
#include "GltfContext.h"
#include "M3gExtension.h"
#include "MeshoptDecoder.h"
#include "MorphBuilder.h"
#include "NodeVisibility.h"
#include "SkinBuilder.h"

#include <cmath>
#include <set>
#include <system_error>

namespace tessera::loaders::gltf {

namespace fs = std::filesystem;

bool isSupportedExtension(const std::string& name) {
    static const std::set<std::string> supported = {
        "KHR_lights_punctual", "KHR_materials_unlit", "KHR_texture_transform",
        "KHR_mesh_quantization", "KHR_materials_emissive_strength",
        "KHR_draco_mesh_compression", "EXT_meshopt_compression", "EXT_mesh_gpu_instancing",
        m3g::NAME, "KHR_node_visibility", "KHR_animation_pointer"};
    return supported.count(name) != 0;
}

void Context::countBytes(std::int64_t n, const std::string& jsonPath) {
    totalBytes += n;
    if (totalBytes > options.maxTotalBytes) {
        fail(Kind::LimitExceeded, jsonPath,
             "buffers and images need " + std::to_string(totalBytes) +
                 " bytes, more than maxTotalBytes (" + std::to_string(options.maxTotalBytes) + ")");
    }
}

namespace {

int componentSize(std::int64_t componentType) {
    switch (componentType) {
    case 5120: case 5121: return 1;
    case 5122: case 5123: return 2;
    case 5125: case 5126: return 4;
    default: return 0;
    }
}

int typeComponents(const std::string& type) {
    if (type == "SCALAR") return 1;
    if (type == "VEC2") return 2;
    if (type == "VEC3") return 3;
    if (type == "VEC4") return 4;
    if (type == "MAT2") return 4;
    if (type == "MAT3") return 9;
    if (type == "MAT4") return 16;
    return 0;
}

const char* componentName(std::int64_t t) {
    switch (t) {
    case 5120: return "BYTE";
    case 5121: return "UNSIGNED_BYTE";
    case 5122: return "SHORT";
    case 5123: return "UNSIGNED_SHORT";
    case 5125: return "UNSIGNED_INT";
    case 5126: return "FLOAT";
    default: return "?";
    }
}

/// Decoded size of a base64 payload, or -1 when it is not base64 (RFC 4648 §4:
/// '=' only as the final padding, which completes a group of 4; no lone 6 bits).
std::int64_t base64Size(std::string_view payload) {
    std::size_t n = payload.size();
    std::size_t pad = 0;
    while (n > 0 && payload[n - 1] == '=') {
        --n;
        ++pad;
    }
    for (char c : payload.substr(0, n)) {
        const bool ok = std::isalnum(static_cast<unsigned char>(c)) || c == '+' || c == '/';
        if (!ok) return -1;
    }
    if (pad > 2 || n % 4 == 1 || (pad > 0 && (n + pad) % 4 != 0)) return -1;
    return std::int64_t(n * 3 / 4);
}

class Validator {
public:
    explicit Validator(Context& c) : ctx(c), d(c.doc) {}

    void run() {
        asset();
        extensions();
        buffers();
        bufferViews();
        accessors();
        images();
        samplers();
        textures();
        materials();
        cameras();
        lights();
        meshes();
        nodes();
        scenes();
        validateSkins(ctx);
        validateMorphTargets(ctx);
        validateAnimations(ctx);
    }

private:
    Context& ctx;
    const json& d;

    // --- typed access with JSON paths ------------------------------------------------
    const json* member(const json& o, const char* key) const {
        auto it = o.find(key);
        return it == o.end() ? nullptr : &*it;
    }
    const json& array(const char* key) const {
        static const json empty = json::array();
        const json* a = member(d, key);
        if (!a) return empty;
        if (!a->is_array()) ctx.fail(Kind::Malformed, pointer("", key), "must be an array");
        for (std::size_t i = 0; i < a->size(); ++i)
            if (!(*a)[i].is_object())
                ctx.fail(Kind::Malformed, pointer("", key, i), "must be an object");
        return *a;
    }
    std::size_t count(const char* key) const {
        const json* a = member(d, key);
        return a && a->is_array() ? a->size() : 0;
    }
    bool isInteger(const json& v) const {
        if (v.is_number_integer()) return true;
        if (v.is_number_float()) {
            const double x = v.get<double>();
            return std::isfinite(x) && std::floor(x) == x && std::fabs(x) < 9.0e15;
        }
        return false;
    }
    std::int64_t toInt(const json& v) const {
        if (v.is_number_unsigned()) {
            auto u = v.get<std::uint64_t>();
            return u > std::uint64_t(INT64_MAX) ? INT64_MAX : std::int64_t(u);
        }
        if (v.is_number_integer()) return v.get<std::int64_t>();
        return std::int64_t(v.get<double>());
    }
    /// An optional integer ≥ minimum (absent: `fallback`).
    std::int64_t integer(const json& o, const char* key, const std::string& path, std::int64_t fallback,
                         bool required, std::int64_t minimum = 0) const {
        const json* v = member(o, key);
        const std::string p = pointer(path, key);
        if (!v) {
            if (required) ctx.fail(Kind::Malformed, p, "required property is missing");
            return fallback;
        }
        if (!isInteger(*v)) ctx.fail(Kind::Malformed, p, "must be an integer");
        const std::int64_t x = toInt(*v);
        if (x < minimum) {
            ctx.fail(Kind::Malformed, p,
                     "value " + std::to_string(x) + " is less than the minimum " + std::to_string(minimum));
        }
        return x;
    }
    /// An optional index into the root array `target` (-1 when absent).
    std::int64_t index(const json& o, const char* key, const std::string& path, const char* target,
                       const char* what, bool required = false) const {
        const std::int64_t i = integer(o, key, path, -1, required, 0);
        if (i >= 0 && std::size_t(i) >= count(target)) {
            ctx.fail(Kind::Malformed, pointer(path, key),
                     std::string(what) + " " + std::to_string(i) + " does not exist (the file has " +
                         std::to_string(count(target)) + ")");
        }
        return i;
    }
    std::int64_t indexValue(const json& v, const std::string& p, const char* target, const char* what) const {
        if (!isInteger(v) || toInt(v) < 0) ctx.fail(Kind::Malformed, p, "must be a non-negative integer");
        const std::int64_t i = toInt(v);
        if (std::size_t(i) >= count(target)) {
            ctx.fail(Kind::Malformed, p,
                     std::string(what) + " " + std::to_string(i) + " does not exist (the file has " +
                         std::to_string(count(target)) + ")");
        }
        return i;
    }
    double number(const json& o, const char* key, const std::string& path, double fallback,
                  bool required = false) const {
        const json* v = member(o, key);
        if (!v) {
            if (required) ctx.fail(Kind::Malformed, pointer(path, key), "required property is missing");
            return fallback;
        }
        if (!v->is_number()) ctx.fail(Kind::Malformed, pointer(path, key), "must be a number");
        return v->get<double>();
    }
    std::string string(const json& o, const char* key, const std::string& path, const char* fallback,
                       bool required = false) const {
        const json* v = member(o, key);
        if (!v) {
            if (required) ctx.fail(Kind::Malformed, pointer(path, key), "required property is missing");
            return fallback;
        }
        if (!v->is_string()) ctx.fail(Kind::Malformed, pointer(path, key), "must be a string");
        return v->get<std::string>();
    }
    void numbers(const json& o, const char* key, const std::string& path, std::size_t n) const {
        const json* v = member(o, key);
        if (!v) return;
        const std::string p = pointer(path, key);
        if (!v->is_array() || v->size() != n)
            ctx.fail(Kind::Malformed, p, "must be an array of " + std::to_string(n) + " numbers");
        for (std::size_t i = 0; i < n; ++i) {
            if (!(*v)[i].is_number()) ctx.fail(Kind::Malformed, pointer(p, i), "must be a number");
            if (!std::isfinite((*v)[i].get<double>()))
                ctx.fail(Kind::Malformed, pointer(p, i), "must be finite");
        }
    }
    const json* object(const json& o, const char* key, const std::string& path) const {
        const json* v = member(o, key);
        if (v && !v->is_object()) ctx.fail(Kind::Malformed, pointer(path, key), "must be an object");
        return v;
    }

    // --- the checks ------------------------------------------------------------------
    void asset() {
        const json* a = object(d, "asset", "");
        if (!a) ctx.fail(Kind::Malformed, "/asset", "required property is missing");
        const std::string version = string(*a, "version", "/asset", "", true);
        if (version.empty() || version[0] != '2' || (version.size() > 1 && version[1] != '.'))
            ctx.fail(Kind::Unsupported, "/asset/version",
                     "glTF version '" + version + "' is not supported (only 2.x)");
    }

    void extensions() {
        std::set<std::string> required;
        if (const json* r = member(d, "extensionsRequired")) {
            if (!r->is_array()) ctx.fail(Kind::Malformed, "/extensionsRequired", "must be an array");
            for (std::size_t i = 0; i < r->size(); ++i) {
                const std::string p = pointer("/extensionsRequired", i);
                if (!(*r)[i].is_string()) ctx.fail(Kind::Malformed, p, "must be a string");
                const std::string name = (*r)[i].get<std::string>();
                if (!isSupportedExtension(name))
                    ctx.fail(Kind::UnsupportedRequiredExtension, p,
                             "required extension '" + name + "' is not supported");
                required.insert(name);
            }
        }
        if (const json* u = member(d, "extensionsUsed")) {
            if (!u->is_array()) ctx.fail(Kind::Malformed, "/extensionsUsed", "must be an array");
            for (std::size_t i = 0; i < u->size(); ++i) {
                const std::string p = pointer("/extensionsUsed", i);
                if (!(*u)[i].is_string()) ctx.fail(Kind::Malformed, p, "must be a string");
                const std::string name = (*u)[i].get<std::string>();
                if (!isSupportedExtension(name))
                    ctx.warn(p, "extension '" + name + "' is not supported; ignored");
            }
        }
    }

    /// Data URI "data:<mime>;base64,<payload>": returns the decoded size.
    std::int64_t dataUri(const std::string& uri, const std::string& p, bool image) const {
        const auto comma = uri.find(',');
        const std::string header = uri.substr(5, comma == std::string::npos ? 0 : comma - 5);
        if (comma == std::string::npos || header.size() < 7 ||
            header.compare(header.size() - 7, 7, ";base64") != 0)
            ctx.fail(Kind::Unsupported, p, "only base64 data URIs are supported");
        const std::string mime = header.substr(0, header.size() - 7);
        const bool known = image ? (mime == "image/png" || mime == "image/jpeg" || mime == "image/bmp" ||
                                    mime == "image/gif")
                                 : (mime == "application/octet-stream" || mime == "application/gltf-buffer");
        if (!known) ctx.fail(Kind::Unsupported, p, "data URI media type '" + mime + "' is not supported");
        const std::int64_t n = base64Size(std::string_view(uri).substr(comma + 1));
        if (n < 0) ctx.fail(Kind::Malformed, p, "data URI is not valid base64");
        return n;
    }

    /// A URI naming a file: confined, existing, within maxFileBytes. Returns its size.
    std::int64_t fileUri(const std::string& uri, const std::string& p, fs::path* resolved) const {
        const auto r = ctx.resolver.resolve(uri);
        if (!r.problem.empty()) ctx.fail(r.forbidden ? Kind::Forbidden : Kind::Malformed, p, r.problem);
        std::error_code ec;
        if (!fs::exists(r.path, ec)) ctx.fail(Kind::NotFound, p, "file '" + r.display + "' not found");
        if (!fs::is_regular_file(r.path, ec))
            ctx.fail(Kind::Io, p, "'" + r.display + "' is not a regular file");
        const auto size = fs::file_size(r.path, ec);
        if (ec) ctx.fail(Kind::Io, p, "cannot read '" + r.display + "': " + ec.message());
        if (std::int64_t(size) > ctx.options.maxFileBytes)
            ctx.fail(Kind::LimitExceeded, p,
                     "file '" + r.display + "' is " + std::to_string(size) +
                         " bytes, more than maxFileBytes (" + std::to_string(ctx.options.maxFileBytes) + ")");
        if (resolved) *resolved = r.path;
        return std::int64_t(size);
    }

    std::vector<std::int64_t> bufferLengths;
    struct View {
        std::int64_t offset, length, stride, buffer;
    };
    std::vector<View> views;
    std::vector<std::int64_t> accessorCounts;

    void buffers() {
        const json& a = array("buffers");
        for (std::size_t i = 0; i < a.size(); ++i) {
            const std::string p = pointer("/buffers", i);
            const std::int64_t length = integer(a[i], "byteLength", p, 0, true, 1);
            bufferLengths.push_back(length);
            const json* uri = member(a[i], "uri");
            if (uri && !uri->is_string()) ctx.fail(Kind::Malformed, p + "/uri", "must be a string");
            std::int64_t actual = 0;
            std::string source;
            if (!uri && isMeshoptFallbackBuffer(ctx, i)) continue; // no data: its views are decoded (MeshoptDecoder)
            if (!uri) {
                if (!(ctx.isGlb && i == 0 && ctx.hasBin)) {
                    ctx.fail(Kind::Malformed, p + "/uri",
                             ctx.isGlb && i == 0 ? "buffer 0 has no uri and the GLB has no BIN chunk"
                                                 : "required property is missing");
                }
                actual = std::int64_t(ctx.binSize);
                source = "the GLB BIN chunk";
            } else if (UriResolver::isDataUri(uri->get<std::string>())) {
                actual = dataUri(uri->get<std::string>(), p + "/uri", false);
                source = "the data URI";
            } else {
                fs::path file;
                actual = fileUri(uri->get<std::string>(), p + "/uri", &file);
                ctx.bufferFileLengths[file.string()].push_back(length);
                source = "file '" + file.filename().string() + "'";
            }
            // A data URI holds exactly byteLength bytes (tinygltf insists on it too);
            // a file or BIN chunk may be longer.
            const bool exact = uri && UriResolver::isDataUri(uri->get<std::string>());
            if (actual < length || (exact && actual != length)) {
                ctx.fail(Kind::Malformed, p + "/byteLength",
                         "buffer declares " + std::to_string(length) + " bytes, " + source + " has " +
                             std::to_string(actual));
            }
            ctx.countBytes(length, p);
        }
    }

    void bufferViews() {
        const json& a = array("bufferViews");
        for (std::size_t i = 0; i < a.size(); ++i) {
            const std::string p = pointer("/bufferViews", i);
            const std::int64_t b = index(a[i], "buffer", p, "buffers", "buffer", true);
            const std::int64_t offset = integer(a[i], "byteOffset", p, 0, false);
            const std::int64_t length = integer(a[i], "byteLength", p, 0, true, 1);
            const std::int64_t stride = integer(a[i], "byteStride", p, 0, false, 4);
            if (stride != 0 && (stride > 252 || stride % 4 != 0))
                ctx.fail(Kind::Malformed, p + "/byteStride",
                         "byteStride " + std::to_string(stride) + " is not a multiple of 4 in [4, 252]");
            const std::int64_t bufferLength = bufferLengths[std::size_t(b)];
            if (offset > bufferLength || length > bufferLength - offset) {
                ctx.fail(Kind::Malformed, p + "/byteLength",
                         "bytes [" + std::to_string(offset) + ", " + std::to_string(offset + length) +
                             ") exceed buffer " + std::to_string(b) + "'s byteLength " +
                             std::to_string(bufferLength));
            }
            views.push_back({offset, length, stride, b});
        }
    }

    /// Checks that `count` elements of `elementSize` bytes at `offset`, `stride` apart,
    /// fit in bufferView `view`; `p` is the accessor (or sparse part) path.
    void fits(std::int64_t view, std::int64_t offset, std::int64_t count, std::int64_t elementSize,
              std::int64_t stride, const std::string& p, const std::string& countPath) const {
        const View& v = views[std::size_t(view)];
        if (offset >= v.length) {
            ctx.fail(Kind::Malformed, p + "/byteOffset",
                     "byteOffset " + std::to_string(offset) + " is beyond bufferView " +
                         std::to_string(view) + "'s " + std::to_string(v.length) + " bytes");
        }
        // count ≤ 2^40 and stride ≤ 252 keep the product far from overflow.
        const bool huge = count > (std::int64_t(1) << 40);
        const std::int64_t end = huge ? INT64_MAX : offset + stride * (count - 1) + elementSize;
        if (end > v.length) {
            ctx.fail(Kind::Malformed, countPath,
                     "count " + std::to_string(count) + " needs " +
                         (huge ? std::string("more") : std::to_string(end)) + " bytes of bufferView " +
                         std::to_string(view) + ", which has " + std::to_string(v.length));
        }
    }

    void accessors() {
        const json& a = array("accessors");
        for (std::size_t i = 0; i < a.size(); ++i) {
            const std::string p = pointer("/accessors", i);
            const std::int64_t componentType = integer(a[i], "componentType", p, 0, true);
            const int cs = componentSize(componentType);
            if (cs == 0)
                ctx.fail(Kind::Malformed, p + "/componentType",
                         "invalid componentType " + std::to_string(componentType));
            const std::string type = string(a[i], "type", p, "", true);
            const int nc = typeComponents(type);
            if (nc == 0) ctx.fail(Kind::Malformed, p + "/type", "invalid type '" + type + "'");
            const std::int64_t n = integer(a[i], "count", p, 0, true, 1);
            if (const json* norm = member(a[i], "normalized"); norm && !norm->is_boolean())
                ctx.fail(Kind::Malformed, p + "/normalized", "must be a boolean");
            const std::int64_t view = index(a[i], "bufferView", p, "bufferViews", "bufferView");
            const std::int64_t offset = integer(a[i], "byteOffset", p, 0, false);
            if (offset % cs != 0)
                ctx.fail(Kind::Malformed, p + "/byteOffset",
                         "byteOffset " + std::to_string(offset) + " is not a multiple of the " +
                             componentName(componentType) + " size " + std::to_string(cs));
            const std::int64_t elementSize = std::int64_t(cs) * nc;
            if (view >= 0) {
                const std::int64_t stride = views[std::size_t(view)].stride ? views[std::size_t(view)].stride
                                                                            : elementSize;
                if (stride < elementSize)
                    ctx.fail(Kind::Malformed, pointer("/bufferViews", view, "byteStride"),
                             "byteStride " + std::to_string(stride) + " is less than accessor " +
                                 std::to_string(i) + "'s element size " + std::to_string(elementSize));
                fits(view, offset, n, elementSize, stride, p, p + "/count");
            } else if (offset != 0) {
                ctx.fail(Kind::Malformed, p + "/byteOffset", "byteOffset without a bufferView");
            }
            if (n > ctx.options.maxVertices)
                ctx.fail(Kind::LimitExceeded, p + "/count",
                         "count " + std::to_string(n) + " exceeds maxVertices (" +
                             std::to_string(ctx.options.maxVertices) + ")");
            accessorCounts.push_back(n);
            if (const json* sparse = object(a[i], "sparse", p)) {
                const std::string sp = p + "/sparse";
                const std::int64_t sn = integer(*sparse, "count", sp, 0, true, 1);
                if (sn > n)
                    ctx.fail(Kind::Malformed, sp + "/count",
                             "sparse count " + std::to_string(sn) + " exceeds the accessor's count " +
                                 std::to_string(n));
                const json* ind = object(*sparse, "indices", sp);
                const json* val = object(*sparse, "values", sp);
                if (!ind) ctx.fail(Kind::Malformed, sp + "/indices", "required property is missing");
                if (!val) ctx.fail(Kind::Malformed, sp + "/values", "required property is missing");
                const std::string ip = sp + "/indices", vp = sp + "/values";
                const std::int64_t iv = index(*ind, "bufferView", ip, "bufferViews", "bufferView", true);
                const std::int64_t ict = integer(*ind, "componentType", ip, 0, true);
                if (ict != 5121 && ict != 5123 && ict != 5125)
                    ctx.fail(Kind::Malformed, ip + "/componentType",
                             "invalid sparse index componentType " + std::to_string(ict));
                const std::int64_t ics = componentSize(ict);
                fits(iv, integer(*ind, "byteOffset", ip, 0, false), sn, ics, ics, ip, sp + "/count");
                const std::int64_t vv = index(*val, "bufferView", vp, "bufferViews", "bufferView", true);
                fits(vv, integer(*val, "byteOffset", vp, 0, false), sn, elementSize, elementSize, vp,
                     sp + "/count");
            }
        }
    }

    void images() {
        const json& a = array("images");
        for (std::size_t i = 0; i < a.size(); ++i) {
            const std::string p = pointer("/images", i);
            const json* uri = member(a[i], "uri");
            const bool hasView = member(a[i], "bufferView") != nullptr;
            if (uri && hasView) ctx.fail(Kind::Malformed, p, "has both uri and bufferView");
            if (!uri && !hasView) ctx.fail(Kind::Malformed, p, "has neither uri nor bufferView");
            if (hasView) {
                const std::int64_t v = index(a[i], "bufferView", p, "bufferViews", "bufferView", true);
                string(a[i], "mimeType", p, "", false);
                ctx.imageSources.push_back({p + "/bufferView", "in bufferView " + std::to_string(v)});
                continue;
            }
            if (!uri->is_string()) ctx.fail(Kind::Malformed, p + "/uri", "must be a string");
            const std::string u = uri->get<std::string>();
            if (UriResolver::isDataUri(u)) {
                ctx.countBytes(dataUri(u, p + "/uri", true), p + "/uri");
                ctx.imageSources.push_back({p + "/uri", "from a data URI"});
            } else {
                fs::path file;
                ctx.countBytes(fileUri(u, p + "/uri", &file), p + "/uri");
                ctx.imageSources.push_back({p + "/uri", "'" + file.filename().string() + "'"});
            }
        }
    }

    void samplers() {
        const json& a = array("samplers");
        for (std::size_t i = 0; i < a.size(); ++i) {
            const std::string p = pointer("/samplers", i);
            auto check = [&](const char* key, std::initializer_list<std::int64_t> allowed) {
                const std::int64_t v = integer(a[i], key, p, -1, false);
                if (v == -1) return;
                for (auto x : allowed)
                    if (v == x) return;
                ctx.fail(Kind::Malformed, pointer(p, key), "invalid value " + std::to_string(v));
            };
            check("magFilter", {9728, 9729});
            check("minFilter", {9728, 9729, 9984, 9985, 9986, 9987});
            check("wrapS", {33071, 33648, 10497});
            check("wrapT", {33071, 33648, 10497});
        }
    }

    void textures() {
        const json& a = array("textures");
        for (std::size_t i = 0; i < a.size(); ++i) {
            const std::string p = pointer("/textures", i);
            index(a[i], "source", p, "images", "image");
            index(a[i], "sampler", p, "samplers", "sampler");
        }
    }

    void textureInfo(const json& o, const char* key, const std::string& path) const {
        const json* t = object(o, key, path);
        if (!t) return;
        const std::string p = pointer(path, key);
        index(*t, "index", p, "textures", "texture", true);
        integer(*t, "texCoord", p, 0, false);
        if (const json* ext = object(*t, "extensions", p))
            if (const json* tt = object(*ext, "KHR_texture_transform", p + "/extensions")) {
                const std::string tp = p + "/extensions/KHR_texture_transform";
                numbers(*tt, "offset", tp, 2);
                numbers(*tt, "scale", tp, 2);
                number(*tt, "rotation", tp, 0.0);
                integer(*tt, "texCoord", tp, 0, false);
            }
    }

    void materials() {
        const json& a = array("materials");
        for (std::size_t i = 0; i < a.size(); ++i) {
            const std::string p = pointer("/materials", i);
            if (const json* pbr = object(a[i], "pbrMetallicRoughness", p)) {
                const std::string pp = p + "/pbrMetallicRoughness";
                numbers(*pbr, "baseColorFactor", pp, 4);
                number(*pbr, "metallicFactor", pp, 1.0);
                number(*pbr, "roughnessFactor", pp, 1.0);
                textureInfo(*pbr, "baseColorTexture", pp);
                textureInfo(*pbr, "metallicRoughnessTexture", pp);
            }
            textureInfo(a[i], "normalTexture", p);
            textureInfo(a[i], "occlusionTexture", p);
            textureInfo(a[i], "emissiveTexture", p);
            numbers(a[i], "emissiveFactor", p, 3);
            const std::string mode = string(a[i], "alphaMode", p, "OPAQUE");
            if (mode != "OPAQUE" && mode != "MASK" && mode != "BLEND")
                ctx.fail(Kind::Malformed, p + "/alphaMode", "invalid alphaMode '" + mode + "'");
            if (number(a[i], "alphaCutoff", p, 0.5) < 0.0)
                ctx.fail(Kind::Malformed, p + "/alphaCutoff", "must be ≥ 0");
            if (const json* ds = member(a[i], "doubleSided"); ds && !ds->is_boolean())
                ctx.fail(Kind::Malformed, p + "/doubleSided", "must be a boolean");
            if (const json* ext = object(a[i], "extensions", p))
                if (const json* es = object(*ext, "KHR_materials_emissive_strength", p + "/extensions"))
                    number(*es, "emissiveStrength", p + "/extensions/KHR_materials_emissive_strength", 1.0);
        }
    }

    void cameras() {
        const json& a = array("cameras");
        for (std::size_t i = 0; i < a.size(); ++i) {
            const std::string p = pointer("/cameras", i);
            const std::string type = string(a[i], "type", p, "", true);
            if (type == "perspective") {
                const json* c = object(a[i], "perspective", p);
                if (!c) ctx.fail(Kind::Malformed, p + "/perspective", "required property is missing");
                const std::string cp = p + "/perspective";
                const double yfov = number(*c, "yfov", cp, 0, true);
                if (!(yfov > 0.0 && yfov < 3.14159265358979))
                    ctx.fail(Kind::Malformed, cp + "/yfov", "must be in (0, π)");
                const double znear = number(*c, "znear", cp, 0, true);
                if (!(znear > 0.0)) ctx.fail(Kind::Malformed, cp + "/znear", "must be > 0");
                if (member(*c, "zfar") && !(number(*c, "zfar", cp, 0) > znear))
                    ctx.fail(Kind::Malformed, cp + "/zfar", "must be > znear");
                if (member(*c, "aspectRatio") && !(number(*c, "aspectRatio", cp, 0) > 0.0))
                    ctx.fail(Kind::Malformed, cp + "/aspectRatio", "must be > 0");
            } else if (type == "orthographic") {
                const json* c = object(a[i], "orthographic", p);
                if (!c) ctx.fail(Kind::Malformed, p + "/orthographic", "required property is missing");
                const std::string cp = p + "/orthographic";
                if (number(*c, "xmag", cp, 0, true) == 0.0)
                    ctx.fail(Kind::Malformed, cp + "/xmag", "must not be 0");
                if (number(*c, "ymag", cp, 0, true) == 0.0)
                    ctx.fail(Kind::Malformed, cp + "/ymag", "must not be 0");
                const double znear = number(*c, "znear", cp, 0, true);
                if (znear < 0.0) ctx.fail(Kind::Malformed, cp + "/znear", "must be ≥ 0");
                if (!(number(*c, "zfar", cp, 0, true) > znear))
                    ctx.fail(Kind::Malformed, cp + "/zfar", "must be > znear");
            } else {
                ctx.fail(Kind::Malformed, p + "/type", "invalid camera type '" + type + "'");
            }
        }
    }

    std::size_t lightCount = 0;
    void lights() {
        const json* ext = object(d, "extensions", "");
        if (!ext) return;
        const json* lp = object(*ext, "KHR_lights_punctual", "/extensions");
        if (!lp) return;
        const json* l = member(*lp, "lights");
        const std::string base = "/extensions/KHR_lights_punctual/lights";
        if (!l) return;
        if (!l->is_array()) ctx.fail(Kind::Malformed, base, "must be an array");
        lightCount = l->size();
        for (std::size_t i = 0; i < l->size(); ++i) {
            const std::string p = pointer(base, i);
            if (!(*l)[i].is_object()) ctx.fail(Kind::Malformed, p, "must be an object");
            const std::string type = string((*l)[i], "type", p, "", true);
            if (type != "directional" && type != "point" && type != "spot")
                ctx.fail(Kind::Malformed, p + "/type", "invalid light type '" + type + "'");
            numbers((*l)[i], "color", p, 3);
            if (number((*l)[i], "intensity", p, 1.0) < 0.0)
                ctx.fail(Kind::Malformed, p + "/intensity", "must be ≥ 0");
            if (type == "spot") {
                const json* s = object((*l)[i], "spot", p);
                if (!s) ctx.fail(Kind::Malformed, p + "/spot", "required property is missing");
                const double outer = number(*s, "outerConeAngle", p + "/spot", 0.7853981633974483);
                const double inner = number(*s, "innerConeAngle", p + "/spot", 0.0);
                if (!(outer > 0.0 && outer <= 1.5707963267948966))
                    ctx.fail(Kind::Malformed, p + "/spot/outerConeAngle", "must be in (0, π/2]");
                if (!(inner >= 0.0 && inner < outer))
                    ctx.fail(Kind::Malformed, p + "/spot/innerConeAngle", "must be in [0, outerConeAngle)");
            }
        }
    }

    void meshes() {
        const json& a = array("meshes");
        for (std::size_t m = 0; m < a.size(); ++m) {
            const std::string mp = pointer("/meshes", m);
            const json* prims = member(a[m], "primitives");
            if (!prims) ctx.fail(Kind::Malformed, mp + "/primitives", "required property is missing");
            if (!prims->is_array() || prims->empty())
                ctx.fail(Kind::Malformed, mp + "/primitives", "must be a non-empty array");
            for (std::size_t k = 0; k < prims->size(); ++k) {
                const std::string p = pointer(mp, "primitives", k);
                const json& prim = (*prims)[k];
                if (!prim.is_object()) ctx.fail(Kind::Malformed, p, "must be an object");
                const json* attrs = object(prim, "attributes", p);
                if (!attrs) ctx.fail(Kind::Malformed, p + "/attributes", "required property is missing");
                for (auto it = attrs->begin(); it != attrs->end(); ++it)
                    indexValue(it.value(), pointer(p + "/attributes", it.key()), "accessors", "accessor");
                const std::int64_t ind = index(prim, "indices", p, "accessors", "accessor");
                if (ind >= 0) {
                    const json& acc = d["accessors"][std::size_t(ind)];
                    const std::int64_t ct = toInt(acc["componentType"]);
                    if (acc["type"] != "SCALAR" || (ct != 5121 && ct != 5123 && ct != 5125))
                        ctx.fail(Kind::Malformed, p + "/indices",
                                 "accessor " + std::to_string(ind) +
                                     " is not SCALAR UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT");
                }
                index(prim, "material", p, "materials", "material");
                const std::int64_t mode = integer(prim, "mode", p, 4, false);
                if (mode > 6) ctx.fail(Kind::Malformed, p + "/mode", "invalid mode " + std::to_string(mode));
            }
        }
    }

    void nodes() {
        const json& a = array("nodes");
        const std::size_t n = a.size();
        parent.assign(n, -1);
        parentSlot.assign(n, 0);
        for (std::size_t i = 0; i < n; ++i) {
            const std::string p = pointer("/nodes", i);
            index(a[i], "mesh", p, "meshes", "mesh");
            index(a[i], "camera", p, "cameras", "camera");
            index(a[i], "skin", p, "skins", "skin");
            numbers(a[i], "matrix", p, 16);
            numbers(a[i], "translation", p, 3);
            numbers(a[i], "rotation", p, 4);
            numbers(a[i], "scale", p, 3);
            if (const json* ext = object(a[i], "extensions", p))
                if (const json* l = object(*ext, "KHR_lights_punctual", p + "/extensions")) {
                    const std::string lp = p + "/extensions/KHR_lights_punctual/light";
                    const json* li = member(*l, "light");
                    if (!li) ctx.fail(Kind::Malformed, lp, "required property is missing");
                    if (!isInteger(*li) || toInt(*li) < 0 || std::size_t(toInt(*li)) >= lightCount)
                        ctx.fail(Kind::Malformed, lp,
                                 "light " + li->dump() + " does not exist (the file has " +
                                     std::to_string(lightCount) + ")");
                }
            const json* children = member(a[i], "children");
            if (!children) continue;
            if (!children->is_array()) ctx.fail(Kind::Malformed, p + "/children", "must be an array");
            for (std::size_t j = 0; j < children->size(); ++j) {
                const std::string cp = pointer(p, "children", j);
                const std::int64_t c = indexValue((*children)[j], cp, "nodes", "node");
                if (std::size_t(c) == i) ctx.fail(Kind::Malformed, cp, "node " + std::to_string(i) + " is its own child");
                if (parent[std::size_t(c)] >= 0)
                    ctx.fail(Kind::Malformed, cp,
                             "node " + std::to_string(c) + " is already a child of node " +
                                 std::to_string(parent[std::size_t(c)]));
                parent[std::size_t(c)] = std::int64_t(i);
                parentSlot[std::size_t(c)] = j;
            }
        }
        // Depths along the parent chains: a chain that comes back to a node being
        // walked is a cycle (every node has at most one parent by now).
        std::vector<std::int64_t> depth(n, -1); // -1 unknown, -2 on the current walk
        std::vector<std::size_t> walk;
        for (std::size_t i = 0; i < n; ++i) {
            walk.clear();
            std::size_t x = i;
            std::int64_t base = 0;
            while (true) {
                if (depth[x] >= 0) {
                    base = depth[x] + 1;
                    break;
                }
                if (depth[x] == -2) {
                    const std::size_t p = std::size_t(parent[x]);
                    ctx.fail(Kind::Malformed, pointer("/nodes", p, "children", parentSlot[x]),
                             "node " + std::to_string(x) + " is its own ancestor (a cycle)");
                }
                depth[x] = -2;
                walk.push_back(x);
                if (parent[x] < 0) {
                    base = 0;
                    break;
                }
                x = std::size_t(parent[x]);
            }
            // walk.back() is the deepest known point; assign depths downward.
            for (std::size_t k = walk.size(); k-- > 0;) {
                depth[walk[k]] = base++;
                if (depth[walk[k]] >= ctx.options.maxNodeDepth)
                    ctx.fail(Kind::LimitExceeded, pointer("/nodes", walk[k]),
                             "the node hierarchy is deeper than maxNodeDepth (" +
                                 std::to_string(ctx.options.maxNodeDepth) + ")");
            }
        }
    }
    std::vector<std::int64_t> parent;
    std::vector<std::size_t> parentSlot;

    void scenes() {
        const json& a = array("scenes");
        for (std::size_t s = 0; s < a.size(); ++s) {
            const std::string p = pointer("/scenes", s);
            const json* roots = member(a[s], "nodes");
            if (!roots) continue;
            if (!roots->is_array()) ctx.fail(Kind::Malformed, p + "/nodes", "must be an array");
            std::set<std::int64_t> seen;
            for (std::size_t k = 0; k < roots->size(); ++k) {
                const std::string np = pointer(p, "nodes", k);
                const std::int64_t r = indexValue((*roots)[k], np, "nodes", "node");
                if (parent[std::size_t(r)] >= 0)
                    ctx.fail(Kind::Malformed, np,
                             "node " + std::to_string(r) + " is not a root node (it is a child of node " +
                                 std::to_string(parent[std::size_t(r)]) + ")");
                if (!seen.insert(r).second)
                    ctx.fail(Kind::Malformed, np, "node " + std::to_string(r) + " is listed twice");
            }
        }
        index(d, "scene", "", "scenes", "scene");
    }
};

} // namespace

void validate(Context& ctx) {
    Validator(ctx).run();
    ctx.m3g = std::make_shared<m3g::Document>(m3g::parseM3gExtension(ctx));
    validateNodeVisibility(ctx);
    checkSchema(ctx);
}

} // namespace tessera::loaders::gltf
