// The state shared by the importer's three phases (parse → validate → build) and
// the helpers they all use: JSON pointers, failing with an ImportError that names
// the file and the JSON path, warnings. Private to the loaders.
#pragma once

#include "UriResolver.h"

#include <loaders/GltfImporter.h>

#include <nlohmann/json.hpp>
#include <tiny_gltf.h>

#include <cstdint>
#include <deque>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace tessera::loaders::gltf {

namespace m3g {
struct Document; // M3gExtension.h
}

using json = nlohmann::json;
using Kind = ImportError::Kind;

/// Extensions this slice implements; a required one outside this set is refused.
bool isSupportedExtension(const std::string& name);

/// Appends reference tokens to a JSON pointer: pointer("/meshes", 2, "primitives").
inline void appendToken(std::string& p, const std::string& token) {
    p += '/';
    for (char c : token) {
        if (c == '~') p += "~0";
        else if (c == '/') p += "~1";
        else p += c;
    }
}
inline void appendToken(std::string& p, const char* token) { appendToken(p, std::string(token)); }
template <class I>
    requires std::is_integral_v<I>
inline void appendToken(std::string& p, I index) {
    p += '/';
    p += std::to_string(index);
}
template <class... T> std::string pointer(std::string base, const T&... tokens) {
    (appendToken(base, tokens), ...);
    return base;
}

struct Context {
    Context(const std::filesystem::path& f, const ImportOptions& o, Diagnostics& d);

    std::filesystem::path file;   ///< as the caller gave it
    std::string name;             ///< file.string(): the first part of every message
    std::filesystem::path folder; ///< absolute, normalised folder of the asset
    const ImportOptions& options;
    Diagnostics& diagnostics;
    UriResolver resolver;

    // Parse phase.
    std::vector<std::uint8_t> bytes; ///< the whole .gltf / .glb
    bool isGlb = false;
    std::size_t jsonOffset = 0, jsonSize = 0;
    bool hasBin = false;
    std::size_t binOffset = 0, binSize = 0;
    json doc;

    // Validate phase: what the file callbacks may read.
    /// normalised path → the byteLength of each buffer naming it, in buffer order
    /// (tinygltf reads the buffers in order; several buffers may share a file).
    std::map<std::string, std::deque<std::int64_t>> bufferFileLengths;
    struct ImageSource {
        std::string jsonPath; ///< /images/i/uri or /images/i/bufferView
        std::string display;  ///< the file name, "bufferView 3" or "data URI"
    };
    std::vector<ImageSource> imageSources;
    std::int64_t totalBytes = 0;
    /// The TESSERA_m3g extension as read by the validate phase (M3gExtension.h).
    std::shared_ptr<m3g::Document> m3g;

    // tinygltf's model, and the images decoded by the OIIO hook.
    tinygltf::Model model;
    std::vector<Ref<Image2D>> images;
    /// An error raised inside a tinygltf callback, rethrown once tinygltf returns.
    std::optional<ImportError> deferred;

    // Decode phase (MeshoptDecoder.cpp, DracoDecoder.cpp): data that replaces what
    // the buffers hold; AccessorReader reads it instead of the buffers.
    std::map<int, std::vector<std::uint8_t>> decodedViews;     ///< bufferView → EXT_meshopt_compression bytes
    std::map<int, std::vector<std::uint8_t>> decodedAccessors; ///< accessor → tight elements (Draco)

    [[noreturn]] void fail(Kind kind, const std::string& jsonPath, const std::string& problem) const {
        throw ImportError(kind, name, jsonPath, problem);
    }
    void warn(const std::string& jsonPath, const std::string& message) {
        diagnostics.warn(jsonPath, message);
    }
    /// Adds `bytes` to the running total and refuses going above maxTotalBytes.
    void countBytes(std::int64_t n, const std::string& jsonPath);
};

// The phases (one file each).
void readAssetFile(Context& ctx);    ///< GltfParse.cpp: bytes, GLB chunks, JSON
/// GltfParse.cpp: as readAssetFile, from bytes held in memory (the in-memory importGltf).
void useAssetBytes(Context& ctx, std::span<const std::byte> bytes);
void validate(Context& ctx);         ///< GltfValidate.cpp: every check with its JSON path
void checkSchema(Context& ctx);      ///< GltfSchemaChecks.cpp: schema rules, called by validate
/// JsonDepth.cpp: refuses JSON nested deeper than MAX_JSON_DEPTH (before any parser runs).
inline constexpr int MAX_JSON_DEPTH = 256;
void checkJsonDepth(const Context& ctx);
void parseWithTinyGltf(Context& ctx); ///< GltfParse.cpp: tinygltf + OIIO image hook
void checkData(Context& ctx);         ///< GltfDataChecks.cpp: the accessors' values
/// SkinAnimationDataChecks.cpp: the values of inverse bind matrices, rotation keys, joints
void checkSkinAnimationData(Context& ctx);
ImportResult buildScene(Context& ctx); ///< SceneBuilder.cpp

} // namespace tessera::loaders::gltf
