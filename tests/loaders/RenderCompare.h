// Helpers for the loader tests that judge an import by its picture: render an
// imported file through Graphics3D (the file's own first camera, or the default
// one) and compare two frames pixel by pixel. Used where the expectation is
// "renders like the uncompressed variant" (Draco) or "shows every instance".
#pragma once

#include "support/ImageCompare.h"

#include <loaders/GltfImporter.h>

#include <engine/Graphics3D.h>
#include <engine/Image2D.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>

namespace loaders_test {

/// The frame of `file` at size × size, also written to tests/output/<name>.png.
inline tessera::Ref<tessera::Image2D> renderFile(const std::filesystem::path& file, const std::string& name,
                                                 int size = 128) {
    tessera::loaders::ImportOptions options;
    options.viewportAspect = 1.0f;
    auto result = tessera::loaders::importGltf(file, options);
    auto image = std::make_shared<tessera::Image2D>(tessera::Image2D::RGBA, size, size);
    tessera::Graphics3D g3d(1);
    g3d.bindTarget(*image);
    g3d.render(*result.world);
    g3d.releaseTarget();
    tessera::test::writeTestOutput(*image, name + ".png");
    return image;
}

struct FrameDifference {
    double meanDelta = 0.0;        ///< mean |a − b| over the RGB channels of all pixels
    double differingFraction = 0.0; ///< pixels with some channel differing by more than `threshold`
};

inline FrameDifference compareFrames(const tessera::Image2D& a, const tessera::Image2D& b, int threshold) {
    FrameDifference d;
    const auto& pa = a.pixels();
    const auto& pb = b.pixels();
    if (pa.size() != pb.size() || pa.empty()) return {255.0, 1.0};
    std::size_t differing = 0, pixels = pa.size() / 4;
    double sum = 0.0;
    for (std::size_t i = 0; i < pixels; ++i) {
        int worst = 0;
        for (std::size_t c = 0; c < 3; ++c) {
            const int delta = std::abs(int(pa[4 * i + c]) - int(pb[4 * i + c]));
            sum += delta;
            worst = std::max(worst, delta);
        }
        differing += worst > threshold;
    }
    d.meanDelta = sum / double(pixels * 3);
    d.differingFraction = double(differing) / double(pixels);
    return d;
}

/// Pixels whose colour differs from the top-left pixel (the background).
inline std::size_t coveredPixels(const tessera::Image2D& image) {
    const auto& p = image.pixels();
    std::size_t n = 0;
    for (std::size_t i = 0; i < p.size(); i += 4)
        n += p[i] != p[0] || p[i + 1] != p[1] || p[i + 2] != p[2];
    return n;
}

} // namespace loaders_test
