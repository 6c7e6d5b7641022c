// One corpus file through the importer and the renderer, and the verdict on the
// outcome: what each file is expected to do (from where it comes from and what
// the Khronos validator says about it), what it did, and whether that is right.
//
//   meant valid (khronos-sample-assets/, khronos-asset-generator/Positive/, and any
//   file the validator finds no error in): imports and renders at 64×64 — or is
//   refused as UnsupportedRequiredExtension with a message naming one of its
//   required extensions that the importer does not implement;
//   invalid (validator errors > 0 elsewhere): refused with an ImportError — unless
//   every one of its validator errors is on the TOLERATED list below.
// Any other exception, or more than the time limit for one file, is a failure.
#pragma once

#include "CorpusManifest.h"

#include <loaders/GltfExtensions.h>
#include <loaders/GltfImporter.h>

#include <engine/Graphics3D.h>
#include <engine/Image2D.h>

#include <chrono>
#include <ctime>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace loaders_test {

/// Validator errors a real engine should load through, each with the reason
/// (GltfCorpusTest reports the files it let through because of them).
inline const std::map<std::string, std::string>& toleratedValidatorErrors() {
    static const std::map<std::string, std::string> list = {
        {"EMPTY_ENTITY", "an empty array or object (\"nodes\": [], \"children\": []) means what an absent one "
                         "means; there is nothing to misread"},
        {"UNEXPECTED_EXTENSION_OBJECT", "an extension object where its extension defines none is ignored, as glTF "
                                        "asks of extension data a loader does not use"},
        {"UNDECLARED_EXTENSION", "an extension object missing from extensionsUsed is read or ignored exactly as if it "
                                 "were listed; exporters forget the list (tinygltf's Cube-textransform)"},
        {"NON_REQUIRED_EXTENSION", "extensionsRequired is honoured whether or not extensionsUsed repeats it"},
        {"DUPLICATE_ELEMENTS", "an extension named twice in extensionsUsed means what it means once"},
        {"INVALID_JSON", "the only such files that parse start with a UTF-8 byte order mark: not allowed, but the "
                         "JSON is unambiguous; the importer warns"},
        {"MESH_PRIMITIVE_POSITION_ACCESSOR_WITHOUT_BOUNDS", "min/max are a hint: the importer takes the bounds from "
                                                            "the vertices, and checks min/max when they are given"},
        {"MESH_PRIMITIVE_NO_TANGENT_SPACE", "fixed-function GL has no normal, clearcoat or anisotropy mapping, so no "
                                            "tangent space is ever needed; Khronos' own ClearCoatTest has it"},
    };
    return list;
}

/// True when `pointer` lies inside an extension object (".../extensions/NAME/...") of an
/// extension the importer does not implement: it ignores that object, so nothing in it
/// can change what is imported.
inline bool insideIgnoredExtension(const std::string& pointer) {
    const std::string token = "/extensions/";
    for (std::size_t at = pointer.find(token); at != std::string::npos; at = pointer.find(token, at + 1)) {
        const std::size_t begin = at + token.size();
        const std::string name = pointer.substr(begin, pointer.find('/', begin) - begin);
        if (!tessera::loaders::isSupportedGltfExtension(name)) return true;
    }
    return false;
}

/// Files outside the meant-valid folders whose outcome goes against the rule above,
/// each with the reason. They are validator tests with warnings only that the importer
/// refuses for a stated reason, or that it accepts for one.
inline const std::map<std::string, std::string>& listedFiles() {
    static const std::map<std::string, std::string> list = {
        {"khronos-validator-tests/base/data/accessor/valid.gltf", "a .gltf buffer without uri has no bytes: refused"},
        {"khronos-validator-tests/base/data/buffer/custom_property.gltf", "a .gltf buffer without uri has no bytes: refused"},
        {"khronos-validator-tests/base/data/json/integer_written_as_float.gltf", "a .gltf buffer without uri has no bytes: refused"},
        {"khronos-validator-tests/base/data/root/named_objects.gltf", "a .gltf buffer without uri has no bytes: refused"},
        {"khronos-validator-tests/base/data/root/unused_objects.gltf", "a .gltf buffer without uri has no bytes: refused"},
        {"khronos-validator-tests/base/data/buffer/valid_placeholder.glb", "a second GLB buffer without uri has no bytes: refused"},
        {"khronos-validator-tests/base/data/buffer/data_uri.glb", "its buffer data URI is not base64: refused as Unsupported"},
        {"khronos-validator-tests/base/data/mesh/valid.gltf", "tinygltf refuses its accessor without a bufferView"},
        {"khronos-validator-tests/base/data/accessor/unknown_type.gltf", "an unknown accessor type (a warning, for later glTF versions) cannot be read: refused"},
        {"khronos-validator-tests/ext/KHR_lights_punctual/data/light/unknown_type.gltf", "an unknown light type cannot be made a Light: refused"},
        {"khronos-validator-tests/base/data/camera/perspective_yfov.gltf", "no perspective projection exists for yfov ≥ π: refused"},
        {"khronos-validator-tests/base/data/glb/extra_data.glb", "bytes after the GLB's declared length: refused (the validator warns)"},
        {"khronos-validator-tests/base/data/image/unrecognized_format.gltf", "every image is decoded at import; one that cannot be is refused"},
        {"khronos-validator-tests/ext/EXT_texture_webp/data/image/valid.gltf", "WebP images cannot be decoded: refused"},
        {"khronos-validator-tests/ext/EXT_texture_webp/data/texture/valid.gltf", "WebP images cannot be decoded: refused"},
        {"khronos-validator-tests/base/data/skin/no_common_root.gltf", "accepted (a warning): joints without a common root are imported, since the mirror skeleton copies each joint's own ancestors; Khronos' Animation_Skin_06 (meant valid) has SKIN_NO_COMMON_ROOT too"},
        {"khronos-validator-tests/base/data/image/invalid_data_uri_mime_type.gltf", "accepted: images are decoded by their content, and GIF data URIs are a deliberate leniency of the importer"},
    };
    return list;
}

/// Seconds one file may take (import + one 64×64 frame): 5 s in an optimised
/// build; sanitizer and debug builds are an order of magnitude slower.
inline double perFileSecondsLimit() {
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
    return 60.0;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
    return 60.0;
#endif
#endif
#ifdef NDEBUG
    return 5.0;
#else
    return 60.0;
#endif
}

enum class Expected { Valid, Invalid };

inline bool meantValid(const CorpusFile& f) {
    return f.source == "khronos-sample-assets" || f.file.rfind("khronos-asset-generator/Positive/", 0) == 0;
}
inline Expected expectedOf(const CorpusFile& f) {
    return meantValid(f) || f.validatorErrors == 0 ? Expected::Valid : Expected::Invalid;
}

inline const char* kindName(tessera::loaders::ImportError::Kind k) {
    using K = tessera::loaders::ImportError::Kind;
    switch (k) {
    case K::NotFound: return "NotFound";
    case K::Io: return "Io";
    case K::Malformed: return "Malformed";
    case K::UnsupportedRequiredExtension: return "UnsupportedRequiredExtension";
    case K::Unsupported: return "Unsupported";
    case K::LimitExceeded: return "LimitExceeded";
    case K::Forbidden: return "Forbidden";
    }
    return "?";
}

struct Outcome {
    enum Status { Loaded, Refused, RenderError, OtherException } status = Loaded;
    tessera::loaders::ImportError::Kind kind{};
    std::string message;  ///< ImportError::what() or the other exception's
    std::string jsonPath; ///< ImportError::jsonPath()
    std::string problem;  ///< ImportError::problem()
    double seconds = 0.0;    ///< wall clock
    double cpuSeconds = 0.0; ///< this process's CPU time: what the limit applies to, since
                             ///< the wall clock also counts other builds sharing the machine
};

/// Imports `path` (aspect 1) and renders its world once into a 64×64 RGBA image.
inline Outcome importAndRender(const std::filesystem::path& path) {
    Outcome out;
    const auto t0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    try {
        tessera::loaders::ImportOptions options;
        options.viewportAspect = 1.0f;
        auto scene = tessera::loaders::importGltf(path, options);
        try {
            tessera::Image2D target(tessera::Image2D::RGBA, 64, 64);
            tessera::Graphics3D g3d(1);
            g3d.bindTarget(target, true, 0);
            g3d.render(*scene.world);
            g3d.releaseTarget();
        } catch (const std::exception& e) {
            out.status = Outcome::RenderError;
            out.message = e.what();
        }
    } catch (const tessera::loaders::ImportError& e) {
        out.status = Outcome::Refused;
        out.kind = e.kind();
        out.message = e.what();
        out.jsonPath = e.jsonPath();
        out.problem = e.problem();
    } catch (const std::exception& e) {
        out.status = Outcome::OtherException;
        out.message = e.what();
    }
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    out.cpuSeconds = double(std::clock() - c0) / CLOCKS_PER_SEC;
    return out;
}

struct Verdict {
    bool ok = true;
    std::string outcome; ///< loaded | loaded (tolerated) | refused | refused (extension) | …
    std::string reason;  ///< why refused / why it is wrong
};

inline std::string joined(const std::vector<std::string>& v, const char* sep = ",") {
    std::string s;
    for (const auto& x : v) s += (s.empty() ? "" : sep) + x;
    return s;
}

inline Verdict judgeByRule(const CorpusFile& f, const Outcome& o);

/// judgeByRule, except that a listed file (listedFiles) may go against the rule.
inline Verdict judge(const CorpusFile& f, const Outcome& o) {
    Verdict v = judgeByRule(f, o);
    auto it = listedFiles().find(f.file);
    if (v.ok || it == listedFiles().end() || meantValid(f) || o.status == Outcome::OtherException ||
        o.status == Outcome::RenderError)
        return v;
    v.ok = true;
    v.outcome = o.status == Outcome::Loaded ? "loaded (listed)" : "refused (listed)";
    v.reason = it->second + (o.status == Outcome::Loaded ? std::string()
                                                         : " — " + std::string(kindName(o.kind)) + ": " +
                                                               (o.jsonPath.empty() ? "" : o.jsonPath + ": ") + o.problem);
    return v;
}

inline Verdict judgeByRule(const CorpusFile& f, const Outcome& o) {
    Verdict v;
    using K = tessera::loaders::ImportError::Kind;
    switch (o.status) {
    case Outcome::OtherException:
        return {false, "other exception", "not an ImportError: " + o.message};
    case Outcome::RenderError:
        return {false, "render error", "imported, then rendering threw: " + o.message};
    case Outcome::Refused:
        v.reason = std::string(kindName(o.kind)) + ": " + (o.jsonPath.empty() ? "" : o.jsonPath + ": ") + o.problem;
        if (expectedOf(f) == Expected::Invalid) {
            v.outcome = "refused";
            return v;
        }
        // A valid file may only be refused for a required extension we lack, named in the message.
        if (o.kind == K::UnsupportedRequiredExtension) {
            for (const auto& ext : f.required)
                if (!tessera::loaders::isSupportedGltfExtension(ext) && o.problem.find(ext) != std::string::npos) {
                    v.outcome = "refused (extension)";
                    return v;
                }
            return {false, "refused", "refused for an extension that is not one of its unsupported required "
                                      "ones [" + joined(f.required) + "]: " + v.reason};
        }
        return {false, "refused", "a valid file was refused: " + v.reason};
    case Outcome::Loaded:
        break;
    }
    if (expectedOf(f) == Expected::Valid) {
        v.outcome = "loaded";
        return v;
    }
    std::vector<std::string> untolerated;
    for (const auto& [code, where] : f.errors) {
        if (toleratedValidatorErrors().count(code) || insideIgnoredExtension(where)) continue;
        untolerated.push_back(code + (where.empty() ? "" : " at " + where));
    }
    if (untolerated.empty() && !f.errors.empty()) {
        v.outcome = "loaded (tolerated)";
        std::vector<std::string> codes;
        for (const auto& e : f.errors) codes.push_back(e.first + (e.second.empty() ? "" : " at " + e.second));
        v.reason = "validator errors tolerated: " + joined(codes, "; ");
        return v;
    }
    return {false, "loaded", "an invalid file was accepted; validator errors: " + joined(untolerated, "; ")};
}

} // namespace loaders_test
