// resolveSamples (see <rasterizer/Resolve.h>): per channel (sum + 2) / 4 of the
// samples' integer values, in the colour format's own bits (format/ColorPixel.h).
#include <rasterizer/Resolve.h>

#include "format/ColorPixel.h"

#include <stdexcept>

namespace tessera::rast {

void resolveSamples(const Surfaces& ms, const ColorSurface& out) {
    if (!ms.color.pixels || !out.pixels) return;
    if (out.format != ms.color.format)
        throw std::invalid_argument("resolveSamples(): the output's colour format differs from the target's");
    if (ms.samples != 1 && ms.samples != MAX_SAMPLES)
        throw std::invalid_argument("resolveSamples(): samples must be 1 or 4");
    const ColorLayout l = colorLayout(ms.color.format);
    const auto n = static_cast<std::uint32_t>(ms.samples);
    for (int y = 0; y < ms.height; ++y) {
        const std::uint8_t* src = ms.color.pixels + static_cast<std::size_t>(y) * ms.color.rowStride;
        std::uint8_t* dst = out.pixels + static_cast<std::size_t>(y) * out.rowStride;
        for (int x = 0; x < ms.width; ++x) {
            std::uint32_t sum[4] = {};
            for (std::uint32_t s = 0; s < n; ++s) {
                const std::uint32_t raw = loadRaw(l, src + (static_cast<std::size_t>(x) * n + s) * static_cast<std::size_t>(l.bytes));
                for (int ch = 0; ch < 4; ++ch) sum[ch] += channelBits(l, raw, ch);
            }
            std::uint32_t raw = 0;
            for (int ch = 0; ch < 4; ++ch)
                if (l.bits[ch]) raw |= ((sum[ch] + n / 2) / n) << l.shift[ch];
            storeRaw(l, dst + static_cast<std::size_t>(x) * static_cast<std::size_t>(l.bytes), raw);
        }
    }
}

} // namespace tessera::rast
