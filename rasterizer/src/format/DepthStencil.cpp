// Depth/stencil formats (see DepthStencil.h).
#include "format/DepthStencil.h"

#include <algorithm>

namespace tessera::rast {

double loadDepth(const DepthSurface& d, int px, int py) noexcept {
    const std::size_t i = static_cast<std::size_t>(py) * d.rowStride + static_cast<std::size_t>(px);
    switch (d.format) {
    case DepthFormat::D16: return static_cast<const std::uint16_t*>(d.values)[i] / D16_MAX;
    case DepthFormat::D24S8: return (static_cast<const std::uint32_t*>(d.values)[i] >> 8) / D24_MAX;
    default: return static_cast<const float*>(d.values)[i];
    }
}

void clearDepthStencil(const Surfaces& target, int x0, int y0, int x1, int y1, bool depth, float depthValue,
                       bool stencil, std::uint8_t stencilValue) noexcept {
    const DepthSurface& d = target.depth;
    const auto ux0 = static_cast<std::size_t>(x0), ux1 = static_cast<std::size_t>(x1) + 1;
    if (d.values && (depth || (stencil && d.format == DepthFormat::D24S8))) {
        for (int y = y0; y <= y1; ++y) {
            const std::size_t row = static_cast<std::size_t>(y) * d.rowStride;
            switch (d.format) {
            case DepthFormat::D16: {
                if (!depth) break;
                std::uint16_t* p = static_cast<std::uint16_t*>(d.values) + row;
                std::fill(p + ux0, p + ux1, static_cast<std::uint16_t>(quantizeUnorm(depthValue, D16_MAX)));
                break;
            }
            case DepthFormat::D24S8: {
                std::uint32_t* p = static_cast<std::uint32_t*>(d.values) + row;
                const std::uint32_t q = quantizeUnorm(depthValue, D24_MAX) << 8;
                for (std::size_t x = ux0; x < ux1; ++x) {
                    std::uint32_t v = p[x];
                    if (depth) v = q | (v & 0xFFu);
                    if (stencil) v = (v & ~0xFFu) | stencilValue;
                    p[x] = v;
                }
                break;
            }
            default: {
                if (!depth) break;
                float* p = static_cast<float*>(d.values) + row;
                std::fill(p + ux0, p + ux1, static_cast<float>(clampDepth(depthValue)));
                break;
            }
            }
        }
    }
    if (stencil && d.format == DepthFormat::D32FS8 && target.stencil.values) {
        for (int y = y0; y <= y1; ++y) {
            std::uint8_t* p = target.stencil.values + static_cast<std::size_t>(y) * target.stencil.rowStride;
            std::fill(p + ux0, p + ux1, stencilValue);
        }
    }
}

double depthOffsetUnit(DepthFormat format, double maxAbsZ) noexcept {
    switch (format) {
    case DepthFormat::D16: return 1.0 / D16_MAX;
    case DepthFormat::D24S8: return 1.0 / D24_MAX;
    default: {
        // Float depth: r = 2^(e − 23) with e the exponent of the largest |z|
        // (z = 1.m · 2^e). frexp gives z = f·2^k, f ∈ [0.5, 1), so e = k − 1.
        // z = 0 (or denormal) takes the smallest normal exponent, −126.
        const auto zf = static_cast<float>(maxAbsZ);
        int k = 0;
        std::frexp(zf, &k);
        int e = k - 1;
        if (!(zf >= 0x1p-126f)) e = -126;
        return std::ldexp(1.0, e - 23);
    }
    }
}

} // namespace tessera::rast
