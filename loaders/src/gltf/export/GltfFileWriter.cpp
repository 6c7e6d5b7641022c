// Files: a .glb (JSON chunk, then one BIN chunk holding the buffer and the PNG
// images; glTF 2.0 §4.4) or a .gltf with `<stem>.bin` and `<stem>_<n>.png`
// beside it. PNGs go through the existing image writer (ImageIO.h writeImage);
// for a .glb they are written to a temporary file and read back as bytes.
#include "ExportState.h"

#include <loaders/ImageIO.h>

#include <engine/Error.h>

#include <atomic>
#include <cctype>
#include <cstdio>
#include <fstream>
#include <iterator>

#include <unistd.h>

namespace tessera::loaders::gltf::exporter {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void ioFail(const fs::path& p, const std::string& what) {
    throw tessera::Error(ErrorCode::Io, "exportGltf(): " + p.string() + ": " + what);
}

void writeBytes(const fs::path& p, const void* data, std::size_t size) {
    std::ofstream out(p, std::ios::binary | std::ios::trunc);
    if (!out) ioFail(p, "cannot be opened for writing");
    out.write(static_cast<const char*>(data), std::streamsize(size));
    out.close();
    if (!out) ioFail(p, "could not be written");
}

/// A relative URI for a file name: RFC 3986 unreserved characters as they are,
/// everything else percent-encoded (glTF URIs are URI-encoded).
std::string uriOf(const std::string& name) {
    static const char* hex = "0123456789ABCDEF";
    std::string out;
    for (unsigned char c : name) {
        if (std::isalnum(c) || c == '-' || c == '.' || c == '_' || c == '~') {
            out += char(c);
        } else {
            out += '%';
            out += hex[c >> 4];
            out += hex[c & 15];
        }
    }
    return out;
}

std::vector<std::uint8_t> pngBytes(const Image2D& image) {
    static std::atomic<unsigned> counter{0};
    const fs::path tmp = fs::temp_directory_path() /
                         ("tessera-export-" + std::to_string(::getpid()) + "-" + std::to_string(counter++) + ".png");
    tessera::loaders::writeImage(image, tmp);
    std::ifstream in(tmp, std::ios::binary);
    std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    in.close();
    std::error_code ec;
    fs::remove(tmp, ec);
    if (bytes.empty()) ioFail(tmp, "the PNG written for an image could not be read back");
    return bytes;
}

void put32(std::vector<std::uint8_t>& out, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) out.push_back(std::uint8_t(v >> (8 * i)));
}

} // namespace

void writeFiles(State& s) {
    std::string ext = s.file.extension().string();
    for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    const bool glb = ext == ".glb";
    const std::string stem = s.file.stem().string();
    const fs::path folder = s.file.parent_path();

    for (std::size_t i = 0; i < s.imageList.size(); ++i) {
        const Image2D& image = *s.imageList[i];
        json& entry = s.doc["images"][i];
        if (!image.getName().empty()) entry["name"] = image.getName();
        if (glb) {
            const auto bytes = pngBytes(image);
            entry["bufferView"] = writeBufferView(s, bytes);
            entry["mimeType"] = "image/png";
        } else {
            const std::string name = stem + "_" + std::to_string(i) + ".png";
            tessera::loaders::writeImage(image, folder / name);
            entry["uri"] = uriOf(name);
        }
    }

    if (!s.bin.empty()) {
        while (s.bin.size() % 4 != 0) s.bin.push_back(0);
        json buffer = {{"byteLength", s.bin.size()}};
        if (!glb) {
            const std::string name = stem + ".bin";
            writeBytes(folder / name, s.bin.data(), s.bin.size());
            buffer["uri"] = uriOf(name);
        }
        s.doc["buffers"] = json::array({std::move(buffer)});
    }

    if (!glb) {
        const std::string text = s.doc.dump(1, ' ', false, json::error_handler_t::replace) + "\n";
        writeBytes(s.file, text.data(), text.size());
        return;
    }
    // Names are bytes in the engine; JSON needs UTF-8: invalid sequences become U+FFFD.
    std::string text = s.doc.dump(-1, ' ', false, json::error_handler_t::replace);
    while (text.size() % 4 != 0) text += ' ';
    std::vector<std::uint8_t> out;
    const std::size_t total = 12 + 8 + text.size() + (s.bin.empty() ? 0 : 8 + s.bin.size());
    if (total > 0xFFFFFFFFu) s.fail("the scene needs more than 4 GiB, more than a .glb holds");
    out.reserve(total);
    put32(out, 0x46546C67); // "glTF"
    put32(out, 2);
    put32(out, std::uint32_t(total));
    put32(out, std::uint32_t(text.size()));
    put32(out, 0x4E4F534A); // "JSON"
    out.insert(out.end(), text.begin(), text.end());
    if (!s.bin.empty()) {
        put32(out, std::uint32_t(s.bin.size()));
        put32(out, 0x004E4942); // "BIN\0"
        out.insert(out.end(), s.bin.begin(), s.bin.end());
    }
    writeBytes(s.file, out.data(), out.size());
}

} // namespace tessera::loaders::gltf::exporter
