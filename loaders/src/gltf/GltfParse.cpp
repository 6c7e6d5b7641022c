// Parse phase: reading the asset file, splitting a GLB into its chunks, parsing
// the JSON (nlohmann, for line/column errors and for the validator's JSON paths),
// and — after validation — tinygltf's parse, with every file read going through
// the UriResolver (FsCallbacks) and every image decoded by OpenImageIO
// (SetImageLoader; tinygltf's bundled stb decoder is never used).
#include "GltfContext.h"

#include <loaders/ImageIO.h>

#include <cstring>
#include <fstream>
#include <system_error>

namespace tessera::loaders::gltf {

namespace fs = std::filesystem;

namespace {

constexpr std::uint32_t GLB_MAGIC = 0x46546C67;      // "glTF"
constexpr std::uint32_t CHUNK_JSON = 0x4E4F534A;     // "JSON"
constexpr std::uint32_t CHUNK_BIN = 0x004E4942;      // "BIN\0"

std::uint32_t readU32(const std::vector<std::uint8_t>& b, std::size_t at) {
    return std::uint32_t(b[at]) | std::uint32_t(b[at + 1]) << 8 | std::uint32_t(b[at + 2]) << 16 |
           std::uint32_t(b[at + 3]) << 24;
}

std::string hex32(std::uint32_t v) {
    static const char* digits = "0123456789ABCDEF";
    std::string s = "0x";
    for (int shift = 28; shift >= 0; shift -= 4) s += digits[(v >> shift) & 0xF];
    return s;
}

/// GLB 2.0 container: 12-byte header (magic, version, length), then chunks of
/// (length, type, data); the first is JSON, an optional second is BIN (glTF 2.0 §4.4).
void splitGlb(Context& ctx) {
    const auto& b = ctx.bytes;
    const std::size_t size = b.size();
    if (size < 12) {
        ctx.fail(Kind::Malformed, "", "truncated GLB: " + std::to_string(size) +
                                          " bytes, shorter than the 12-byte header");
    }
    const std::uint32_t version = readU32(b, 4), length = readU32(b, 8);
    if (version != 2) {
        ctx.fail(Kind::Malformed, "",
                 "unsupported GLB version " + std::to_string(version) + " (expected 2)");
    }
    if (length > size) {
        ctx.fail(Kind::Malformed, "", "truncated GLB: the header says " + std::to_string(length) +
                                          " bytes, the file has " + std::to_string(size));
    }
    if (length < size) {
        ctx.fail(Kind::Malformed, "", "GLB length " + std::to_string(length) +
                                          " in the header does not match the file size " +
                                          std::to_string(size));
    }
    if (length < 20) ctx.fail(Kind::Malformed, "", "truncated GLB: no JSON chunk");
    const std::uint32_t jsonLength = readU32(b, 12), jsonType = readU32(b, 16);
    if (jsonType != CHUNK_JSON) {
        ctx.fail(Kind::Malformed, "",
                 "the first GLB chunk has type " + hex32(jsonType) + ", not JSON (0x4E4F534A)");
    }
    if (std::uint64_t(jsonLength) + 20 > length) {
        ctx.fail(Kind::Malformed, "", "truncated GLB: the JSON chunk of " +
                                          std::to_string(jsonLength) + " bytes ends after the file's " +
                                          std::to_string(length) + " bytes");
    }
    if (jsonLength % 4 != 0)
        ctx.fail(Kind::Malformed, "", "the GLB JSON chunk has length " + std::to_string(jsonLength) +
                                          ", not a multiple of 4");
    ctx.jsonOffset = 20;
    ctx.jsonSize = jsonLength;
    std::size_t at = 20 + std::size_t(jsonLength);
    // Later chunks: the BIN chunk is used, unknown chunk types are skipped (§4.4.3).
    bool first = true;
    while (at < length) {
        if (length - at < 8) {
            ctx.fail(Kind::Malformed, "", "truncated GLB: " + std::to_string(length - at) +
                                              " stray bytes after the chunk at offset " +
                                              std::to_string(at - 8));
        }
        const std::uint32_t chunkLength = readU32(b, at), chunkType = readU32(b, at + 4);
        if (std::uint64_t(at) + 8 + chunkLength > length) {
            ctx.fail(Kind::Malformed, "", "truncated GLB: the chunk at offset " + std::to_string(at) +
                                              " declares " + std::to_string(chunkLength) +
                                              " bytes, but the file ends after " +
                                              std::to_string(length - at - 8));
        }
        if (chunkLength % 4 != 0)
            ctx.fail(Kind::Malformed, "", "the GLB chunk at offset " + std::to_string(at) + " has length " +
                                              std::to_string(chunkLength) + ", not a multiple of 4");
        if (chunkType == CHUNK_BIN && !first)
            ctx.fail(Kind::Malformed, "", "the GLB has a second BIN chunk at offset " + std::to_string(at));
        if (chunkType == CHUNK_BIN && first) {
            ctx.hasBin = true;
            ctx.binOffset = at + 8;
            ctx.binSize = chunkLength;
        }
        first = false;
        at += 8 + std::size_t(chunkLength);
    }
}

/// "[json.exception.parse_error.101] parse error at line 1, column 9: syntax error …" → the reason.
std::string jsonReason(const std::string& what) {
    std::size_t at = what.find("parse error");
    if (at == std::string::npos) return what;
    at = what.find(": ", at);
    return at == std::string::npos ? what : what.substr(at + 2);
}

void parseJson(Context& ctx) {
    const char* begin = reinterpret_cast<const char*>(ctx.bytes.data()) + ctx.jsonOffset;
    std::size_t size = ctx.jsonSize;
    std::size_t skipped = 0;
    if (size >= 3 && std::memcmp(begin, "\xEF\xBB\xBF", 3) == 0) {
        skipped = 3; // a UTF-8 byte order mark: not allowed by the spec, harmless here
        ctx.warn("", "the JSON starts with a UTF-8 byte order mark");
    }
    try {
        ctx.doc = json::parse(begin + skipped, begin + size);
    } catch (const json::parse_error& e) {
        // e.byte is the 1-based index of the offending byte: turn it into line/column.
        std::size_t end = std::min<std::size_t>(e.byte == 0 ? 0 : e.byte - 1, size - skipped);
        std::size_t line = 1, column = 1;
        for (std::size_t i = 0; i < end; ++i) {
            if (begin[skipped + i] == '\n') {
                ++line;
                column = 1;
            } else {
                ++column;
            }
        }
        ctx.fail(Kind::Malformed, "", "invalid JSON at line " + std::to_string(line) + ", column " +
                                          std::to_string(column) + ": " + jsonReason(e.what()));
    } catch (const json::exception& e) {
        ctx.fail(Kind::Malformed, "", std::string("invalid JSON: ") + e.what());
    }
    if (!ctx.doc.is_object()) ctx.fail(Kind::Malformed, "", "the JSON root is not an object");
}

/// tinygltf looks for a URI's file at JoinPath(base, uri), base the folder or ".";
/// for an absolute URI (allowOutsideAssetFolder) that is "<base>//<absolute path>",
/// which would be read as a path below base: the URI's own path is after "<base>/".
fs::path unjoin(const Context& ctx, const std::string& path) {
    for (std::string base : {ctx.folder.string(), std::string(".")}) {
        if (base.empty() || base.back() != '/') base += '/';
        if (path.size() > base.size() + 1 && path.compare(0, base.size(), base) == 0 && path[base.size()] == '/')
            return fs::path(path.substr(base.size()));
    }
    return fs::path(path);
}

// FsCallbacks: tinygltf joins the asset's folder (or ".") with the decoded URI
// and asks whether the file exists before reading it.
bool fileExists(const std::string& path, void* user) {
    auto& ctx = *static_cast<Context*>(user);
    try {
        std::error_code ec;
        const fs::path p = unjoin(ctx, path);
        return ctx.resolver.allows(p) && fs::is_regular_file(ctx.resolver.normalise(p), ec);
    } catch (...) {
        return false;
    }
}

std::string expandFilePath(const std::string& path, void*) { return path; }

bool readWholeFile(std::vector<unsigned char>* out, std::string* err, const std::string& path,
                   void* user) {
    auto& ctx = *static_cast<Context*>(user);
    try {
        const fs::path p = ctx.resolver.normalise(unjoin(ctx, path));
        if (!ctx.resolver.allows(p)) {
            if (err) *err = "outside the asset's folder";
            return false;
        }
        std::error_code ec;
        const auto size = fs::file_size(p, ec);
        if (ec) {
            if (err) *err = ec.message();
            return false;
        }
        if (std::int64_t(size) > ctx.options.maxFileBytes) {
            ctx.deferred = ImportError(Kind::LimitExceeded, ctx.name, "",
                                       "file '" + p.filename().string() + "' is " +
                                           std::to_string(size) + " bytes, more than maxFileBytes (" +
                                           std::to_string(ctx.options.maxFileBytes) + ")");
            return false;
        }
        std::ifstream in(p, std::ios::binary);
        if (!in) {
            if (err) *err = "cannot open";
            return false;
        }
        // tinygltf wants a buffer file to be exactly byteLength long; the spec only
        // asks it to be at least that long, so a longer one is cut (already validated).
        std::size_t keep = size;
        if (auto it = ctx.bufferFileLengths.find(p.string());
            it != ctx.bufferFileLengths.end() && !it->second.empty()) {
            keep = std::min<std::size_t>(keep, std::size_t(it->second.front()));
            it->second.pop_front();
        }
        out->resize(keep);
        in.read(reinterpret_cast<char*>(out->data()), std::streamsize(keep));
        if (!in) {
            if (err) *err = "read error";
            return false;
        }
        return true;
    } catch (const std::exception& e) {
        if (err) *err = e.what();
        return false;
    }
}

bool writeWholeFile(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
    if (err) *err = "the importer never writes files";
    return false;
}

/// tinygltf's image hook: decodes with OIIO into ctx.images[index]; tinygltf's own
/// Image keeps only the dimensions.
bool loadImage(tinygltf::Image* image, const int index, std::string* err, std::string*, int, int,
               const unsigned char* bytes, int size, void* user) {
    auto& ctx = *static_cast<Context*>(user);
    if (index < 0 || std::size_t(index) >= ctx.imageSources.size()) return false;
    const auto& source = ctx.imageSources[std::size_t(index)];
    try {
        auto decoded = readImage(std::span(bytes, std::size_t(size > 0 ? size : 0)), ctx.name,
                                 source.jsonPath, ctx.options.imageLimits);
        image->width = decoded->getWidth();
        image->height = decoded->getHeight();
        image->component = Image2D::bytesPerPixel(decoded->getFormat());
        image->bits = 8;
        image->pixel_type = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
        // The pixels count towards maxTotalBytes too: many images naming one small,
        // well-compressed file would otherwise decode to any amount of memory. The
        // header was checked against imageLimits before this image's allocation, so
        // the total is exceeded by at most one image.
        ctx.countBytes(std::int64_t(decoded->pixels().size()), source.jsonPath);
        ctx.images[std::size_t(index)] = std::move(decoded);
        return true;
    } catch (const ImportError& e) {
        ctx.deferred = ImportError(e.kind(), ctx.name, source.jsonPath,
                                   "image " + source.display + ": " + e.problem());
    } catch (const std::exception& e) {
        ctx.deferred = ImportError(Kind::Malformed, ctx.name, source.jsonPath,
                                   "image " + source.display + ": " + e.what());
    }
    if (err) *err += "image decoding failed\n";
    return false;
}

std::string firstLine(const std::string& s) {
    std::string line = s.substr(0, s.find('\n'));
    return line.empty() ? std::string("tinygltf failed without a message") : line;
}

/// The bytes are in ctx.bytes: GLB or JSON (by the magic), then the JSON parse.
void splitAndParse(Context& ctx);

} // namespace

void readAssetFile(Context& ctx) {
    std::error_code ec;
    if (!fs::exists(ctx.file, ec)) ctx.fail(Kind::NotFound, "", "file not found");
    if (!fs::is_regular_file(ctx.file, ec)) ctx.fail(Kind::Io, "", "not a regular file");
    const auto size = fs::file_size(ctx.file, ec);
    if (ec) ctx.fail(Kind::Io, "", "cannot read the file size: " + ec.message());
    if (std::int64_t(size) > ctx.options.maxFileBytes || size >= (1ull << 32)) {
        ctx.fail(Kind::LimitExceeded, "", "the file is " + std::to_string(size) +
                                              " bytes, more than maxFileBytes (" +
                                              std::to_string(ctx.options.maxFileBytes) + ")");
    }
    std::ifstream in(ctx.file, std::ios::binary);
    if (!in) ctx.fail(Kind::Io, "", "cannot open the file for reading");
    ctx.bytes.resize(size);
    in.read(reinterpret_cast<char*>(ctx.bytes.data()), std::streamsize(size));
    if (!in && size > 0) ctx.fail(Kind::Io, "", "read error");
    splitAndParse(ctx);
}

void useAssetBytes(Context& ctx, std::span<const std::byte> bytes) {
    const std::size_t size = bytes.size();
    if (std::int64_t(size) > ctx.options.maxFileBytes || size >= (1ull << 32)) {
        ctx.fail(Kind::LimitExceeded, "", "the file is " + std::to_string(size) +
                                              " bytes, more than maxFileBytes (" +
                                              std::to_string(ctx.options.maxFileBytes) + ")");
    }
    ctx.bytes.resize(size);
    if (size > 0) std::memcpy(ctx.bytes.data(), bytes.data(), size);
    splitAndParse(ctx);
}

namespace {

void splitAndParse(Context& ctx) {
    const std::size_t size = ctx.bytes.size();
    // The magic decides, not the extension (glTF 2.0 §4.4.2).
    ctx.isGlb = size >= 4 && readU32(ctx.bytes, 0) == GLB_MAGIC;
    if (ctx.isGlb) {
        splitGlb(ctx);
    } else {
        if (size == 0) ctx.fail(Kind::Malformed, "", "the file is empty");
        ctx.jsonOffset = 0;
        ctx.jsonSize = size;
    }
    checkJsonDepth(ctx);
    parseJson(ctx);
}

} // namespace

void parseWithTinyGltf(Context& ctx) {
    tinygltf::TinyGLTF loader;
    tinygltf::FsCallbacks callbacks{};
    callbacks.FileExists = &fileExists;
    callbacks.ExpandFilePath = &expandFilePath;
    callbacks.ReadWholeFile = &readWholeFile;
    callbacks.WriteWholeFile = &writeWholeFile;
    callbacks.user_data = &ctx;
    loader.SetFsCallbacks(callbacks);
    loader.SetImageLoader(&loadImage, &ctx);
    ctx.images.assign(ctx.imageSources.size(), nullptr);

    std::string err, warn;
    const std::string base = ctx.folder.string();
    bool ok = false;
    if (ctx.isGlb) {
        ok = loader.LoadBinaryFromMemory(&ctx.model, &err, &warn, ctx.bytes.data(),
                                         static_cast<unsigned>(ctx.bytes.size()), base);
    } else {
        ok = loader.LoadASCIIFromString(&ctx.model, &err, &warn,
                                        reinterpret_cast<const char*>(ctx.bytes.data()),
                                        static_cast<unsigned>(ctx.bytes.size()), base);
    }
    if (ctx.deferred) throw *ctx.deferred;
    if (!ok) ctx.fail(Kind::Malformed, "", "tinygltf: " + firstLine(err));
    for (std::size_t i = 0; i < ctx.images.size(); ++i) {
        if (!ctx.images[i]) {
            ctx.fail(Kind::Malformed, ctx.imageSources[i].jsonPath,
                     "image " + ctx.imageSources[i].display + " could not be loaded");
        }
    }
}

} // namespace tessera::loaders::gltf
