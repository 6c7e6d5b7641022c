// Golden-image comparison for tests. Compares an RGBA8 image with a PNG in
// tests/golden/ channel by channel and reports the largest and mean absolute
// difference. On failure it writes <name>.actual.png, <name>.expected.png and
// <name>.diff.png (|a − e| × 8 per channel, alpha forced opaque) under the build's
// tests/output/ folder, and the result's summary names them.
// TESSERA_UPDATE_GOLDEN=1 in the environment rewrites the golden instead.
#pragma once

#include <engine/Image2D.h>

#include <string>

namespace tessera::test {

struct Tolerance {
    int maxDelta = 0;        ///< largest allowed |actual − expected| of any channel, 0–255
    double meanDelta = 0.0;  ///< largest allowed mean over all channels
};

struct CompareResult {
    bool passed = false;
    int maxDelta = 0;
    double meanDelta = 0.0;
    std::string summary;     ///< one line for the test log
};

/// Compares `actual` (RGBA or RGB) with tests/golden/<name>.png.
CompareResult compareWithGolden(const Image2D& actual, const std::string& name, Tolerance tolerance);

/// Writes an image as PNG into tests/output/ and returns its path (for inspection).
std::string writeTestOutput(const Image2D& image, const std::string& fileName);

} // namespace tessera::test
