// Golden-image comparison: see ImageCompare.h.
#include "support/ImageCompare.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <sstream>
#include <vector>

namespace tessera::test {
namespace {

namespace fs = std::filesystem;

// RGBA8 copy of an Image2D (RGB gets alpha 255).
std::vector<std::uint8_t> toRgba(const Image2D& image) {
    const int n = image.getWidth() * image.getHeight();
    const int bpp = Image2D::bytesPerPixel(image.getFormat());
    std::vector<std::uint8_t> out(static_cast<std::size_t>(n) * 4);
    const auto& px = image.pixels();
    for (int i = 0; i < n; ++i) {
        const std::uint8_t* s = &px[static_cast<std::size_t>(i * bpp)];
        std::uint8_t* d = &out[static_cast<std::size_t>(i) * 4];
        switch (image.getFormat()) {
        case Image2D::RGBA: d[0] = s[0]; d[1] = s[1]; d[2] = s[2]; d[3] = s[3]; break;
        case Image2D::RGB: d[0] = s[0]; d[1] = s[1]; d[2] = s[2]; d[3] = 255; break;
        case Image2D::LUMINANCE: d[0] = d[1] = d[2] = s[0]; d[3] = 255; break;
        case Image2D::LUMINANCE_ALPHA: d[0] = d[1] = d[2] = s[0]; d[3] = s[1]; break;
        case Image2D::ALPHA: d[0] = d[1] = d[2] = 255; d[3] = s[0]; break;
        }
    }
    return out;
}

bool writePng(const fs::path& path, int w, int h, const std::vector<std::uint8_t>& rgba) {
    fs::create_directories(path.parent_path());
    auto out = OIIO::ImageOutput::create(path.string());
    if (!out) return false;
    OIIO::ImageSpec spec(w, h, 4, OIIO::TypeDesc::UINT8);
    if (!out->open(path.string(), spec)) return false;
    const bool ok = out->write_image(OIIO::TypeDesc::UINT8, rgba.data());
    return out->close() && ok;
}

bool readPng(const fs::path& path, int& w, int& h, std::vector<std::uint8_t>& rgba) {
    auto in = OIIO::ImageInput::open(path.string());
    if (!in) return false;
    const OIIO::ImageSpec& spec = in->spec();
    w = spec.width;
    h = spec.height;
    rgba.assign(static_cast<std::size_t>(w) * h * 4, 255);
    // Read as 4 channels; a 3-channel golden keeps alpha 255 (the fill above).
    const int channels = std::min(spec.nchannels, 4);
    std::vector<std::uint8_t> tmp(static_cast<std::size_t>(w) * h * channels);
    if (!in->read_image(0, 0, 0, channels, OIIO::TypeDesc::UINT8, tmp.data())) return false;
    for (std::size_t i = 0; i < static_cast<std::size_t>(w) * h; ++i)
        for (int c = 0; c < channels; ++c) rgba[i * 4 + c] = tmp[i * channels + c];
    return in->close();
}

fs::path outputDir() { return fs::path(TESSERA_TEST_OUTPUT_DIR); }

} // namespace

std::string writeTestOutput(const Image2D& image, const std::string& fileName) {
    const fs::path path = outputDir() / fileName;
    writePng(path, image.getWidth(), image.getHeight(), toRgba(image));
    return path.string();
}

CompareResult compareWithGolden(const Image2D& actual, const std::string& name, Tolerance tolerance) {
    CompareResult result;
    const fs::path golden = fs::path(TESSERA_GOLDEN_DIR) / (name + ".png");
    const int w = actual.getWidth(), h = actual.getHeight();
    const auto a = toRgba(actual);

    if (const char* update = std::getenv("TESSERA_UPDATE_GOLDEN"); update && std::string(update) == "1") {
        result.passed = writePng(golden, w, h, a);
        result.summary = "golden " + golden.string() + (result.passed ? " rewritten" : " could not be written");
        return result;
    }

    int ew = 0, eh = 0;
    std::vector<std::uint8_t> e;
    if (!readPng(golden, ew, eh, e)) {
        writePng(outputDir() / (name + ".actual.png"), w, h, a);
        result.summary = "golden " + golden.string() + " missing or unreadable; actual written to " +
                         (outputDir() / (name + ".actual.png")).string() +
                         " (TESSERA_UPDATE_GOLDEN=1 creates it)";
        return result;
    }
    if (ew != w || eh != h) {
        std::ostringstream s;
        s << "size mismatch: actual " << w << "x" << h << ", golden " << ew << "x" << eh;
        result.summary = s.str();
        return result;
    }

    std::vector<std::uint8_t> diff(a.size());
    long long sum = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        const int d = std::abs(int(a[i]) - int(e[i]));
        result.maxDelta = std::max(result.maxDelta, d);
        sum += d;
        diff[i] = (i % 4 == 3) ? 255 : static_cast<std::uint8_t>(std::min(255, d * 8));
    }
    result.meanDelta = a.empty() ? 0.0 : double(sum) / double(a.size());
    result.passed = result.maxDelta <= tolerance.maxDelta && result.meanDelta <= tolerance.meanDelta;

    std::ostringstream s;
    s << name << ": max delta " << result.maxDelta << " (allowed " << tolerance.maxDelta << "), mean delta "
      << result.meanDelta << " (allowed " << tolerance.meanDelta << ")";
    if (!result.passed) {
        writePng(outputDir() / (name + ".actual.png"), w, h, a);
        writePng(outputDir() / (name + ".expected.png"), w, h, e);
        writePng(outputDir() / (name + ".diff.png"), w, h, diff);
        s << "; wrote " << (outputDir() / name).string() << ".{actual,expected,diff}.png";
    }
    result.summary = s.str();
    return result;
}

} // namespace tessera::test
