// Image files through OpenImageIO (the only place the loaders touch it): decoding
// into Image2D and writing Image2D out. Decoding checks the header's size against
// ImageLimits before any pixel is read, converts every sample type to 8 bits and
// keeps at most the first four channels (GLTF-MAPPING.md §3.13: grey → LUMINANCE,
// grey + alpha → LUMINANCE_ALPHA, RGB, RGBA). Alpha is kept unassociated, as PNG
// stores it and as GLES expects texture alpha.
#include <loaders/ImageIO.h>

#include <loaders/ImportError.h>

#include "PngIccStrip.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <system_error>

namespace tessera::loaders {

namespace {

using Kind = ImportError::Kind;

/// OIIO chooses its reader by extension; images held in memory have none, so the
/// format is sniffed from the magic bytes (glTF allows PNG and JPEG; the others
/// are for extensions and for files written by hand).
const char* sniffExtension(std::span<const std::uint8_t> b) {
    auto starts = [&](std::initializer_list<int> magic) {
        if (b.size() < magic.size()) return false;
        std::size_t i = 0;
        for (int m : magic)
            if (b[i++] != static_cast<std::uint8_t>(m)) return false;
        return true;
    };
    if (starts({0x89, 'P', 'N', 'G'})) return "png";
    if (starts({0xFF, 0xD8, 0xFF})) return "jpg";
    if (starts({'B', 'M'})) return "bmp";
    if (starts({'G', 'I', 'F', '8'})) return "gif";
    if (b.size() >= 12 && starts({'R', 'I', 'F', 'F'}) && std::memcmp(b.data() + 8, "WEBP", 4) == 0)
        return "webp";
    if (starts({'I', 'I', 42, 0}) || starts({'M', 'M', 0, 42})) return "tif";
    if (starts({0x76, 0x2F, 0x31, 0x01})) return "exr";
    return nullptr;
}

std::string firstLine(std::string s) {
    if (auto nl = s.find('\n'); nl != std::string::npos) s.resize(nl);
    while (!s.empty() && (s.back() == '\r' || s.back() == ' ')) s.pop_back();
    return s.empty() ? std::string("unknown error") : s;
}

Image2D::Format formatFor(int channels) {
    switch (channels) {
    case 1: return Image2D::LUMINANCE;
    case 2: return Image2D::LUMINANCE_ALPHA;
    case 3: return Image2D::RGB;
    default: return Image2D::RGBA;
    }
}

/// Opens `name` (through `proxy` when given), checks the limits, reads 8-bit pixels.
Ref<Image2D> decode(const std::string& name, OIIO::Filesystem::IOProxy* proxy,
                    const std::string& errorFile, const std::string& jsonPath,
                    const ImageLimits& limits) {
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    if (proxy) {
        void* pointer = proxy;
        config.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &pointer);
    }
    auto in = OIIO::ImageInput::open(name, &config);
    if (!in) {
        throw ImportError(Kind::Malformed, errorFile, jsonPath,
                          "cannot decode image: " + firstLine(OIIO::geterror()));
    }
    const OIIO::ImageSpec& spec = in->spec();
    const std::int64_t w = spec.width, h = spec.height;
    if (w <= 0 || h <= 0 || spec.nchannels <= 0) {
        throw ImportError(Kind::Malformed, errorFile, jsonPath,
                          "image has no pixels (" + std::to_string(w) + "x" + std::to_string(h) +
                              ", " + std::to_string(spec.nchannels) + " channels)");
    }
    const int maxEdge = std::min(limits.maxEdge, 8192); // Image2D's own bound
    if (w > maxEdge || h > maxEdge || w * h > limits.maxPixels) {
        throw ImportError(Kind::LimitExceeded, errorFile, jsonPath,
                          "image is " + std::to_string(w) + "x" + std::to_string(h) +
                              ", larger than the limit of " + std::to_string(maxEdge) +
                              " pixels per edge and " + std::to_string(limits.maxPixels) +
                              " pixels");
    }
    const int channels = std::min(spec.nchannels, 4);
    std::vector<std::uint8_t> pixels(static_cast<std::size_t>(w * h * channels));
    if (!in->read_image(0, 0, 0, channels, OIIO::TypeDesc::UINT8, pixels.data())) {
        throw ImportError(Kind::Malformed, errorFile, jsonPath,
                          "cannot decode image: " + firstLine(in->geterror()));
    }
    in->close();
    return std::make_shared<Image2D>(formatFor(channels), static_cast<int>(w),
                                     static_cast<int>(h), std::move(pixels));
}

} // namespace

Ref<Image2D> readImage(const std::filesystem::path& file, const ImageLimits& limits) {
    const std::string name = file.string();
    std::error_code ec;
    if (!std::filesystem::exists(file, ec)) {
        throw ImportError(Kind::NotFound, name, "", "file not found");
    }
    if (!std::filesystem::is_regular_file(file, ec)) {
        throw ImportError(Kind::Io, name, "", "not a regular file");
    }
    std::ifstream probe(file, std::ios::binary);
    if (!probe) throw ImportError(Kind::Io, name, "", "cannot open file for reading");
    probe.close();
    return decode(name, nullptr, name, "", limits);
}

Ref<Image2D> readImage(std::span<const std::uint8_t> bytes, const std::string& name,
                       const std::string& jsonPath, const ImageLimits& limits) {
    if (bytes.empty()) throw ImportError(Kind::Malformed, name, jsonPath, "image data is empty");
    const char* ext = sniffExtension(bytes);
    if (!ext) {
        throw ImportError(Kind::Malformed, name, jsonPath,
                          "cannot decode image: unrecognised image format");
    }
    // PNG colour profiles are not used, and OIIO 2.4 mis-reads malformed ones (PngIccStrip.h).
    const std::vector<std::uint8_t> stripped =
        std::strcmp(ext, "png") == 0 ? image::withoutIccProfile(bytes) : std::vector<std::uint8_t>();
    if (!stripped.empty()) bytes = stripped;
    OIIO::Filesystem::IOMemReader proxy(bytes.data(), bytes.size());
    return decode(std::string("memory.") + ext, &proxy, name, jsonPath, limits);
}

void writeImage(const Image2D& image, const std::filesystem::path& file) {
    const std::string name = file.string();
    auto fail = [&](const std::string& reason) {
        throw tessera::Error(ErrorCode::Io, "writeImage(): " + name + ": " + firstLine(reason));
    };
    int channels = 4;
    switch (image.getFormat()) {
    case Image2D::ALPHA:
    case Image2D::LUMINANCE: channels = 1; break;
    case Image2D::LUMINANCE_ALPHA: channels = 2; break;
    case Image2D::RGB: channels = 3; break;
    case Image2D::RGBA: channels = 4; break;
    }
    auto out = OIIO::ImageOutput::create(name);
    if (!out) fail(OIIO::geterror());
    OIIO::ImageSpec spec(image.getWidth(), image.getHeight(), channels, OIIO::TypeDesc::UINT8);
    if (channels == 2 || channels == 4) spec.alpha_channel = channels - 1;
    spec.attribute("oiio:UnassociatedAlpha", 1);
    if (!out->open(name, spec)) fail(out->geterror());
    if (!out->write_image(OIIO::TypeDesc::UINT8, image.pixels().data())) fail(out->geterror());
    if (!out->close()) fail(out->geterror());
}

} // namespace tessera::loaders
