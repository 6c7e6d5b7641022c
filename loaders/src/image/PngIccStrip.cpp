// PNG iCCP stripping (see the header for why).
#include "PngIccStrip.h"

#include <cstring>

namespace tessera::loaders::image {

std::vector<std::uint8_t> withoutIccProfile(std::span<const std::uint8_t> png) {
    constexpr std::size_t SIGNATURE = 8, HEADER = 8, CRC = 4;
    std::vector<std::uint8_t> out;
    bool stripped = false;
    std::size_t at = SIGNATURE, kept = 0; // [kept, at) is still to be copied
    while (at + HEADER <= png.size()) {
        const std::uint64_t length = std::uint64_t(png[at]) << 24 | std::uint64_t(png[at + 1]) << 16 |
                                     std::uint64_t(png[at + 2]) << 8 | std::uint64_t(png[at + 3]);
        const std::uint64_t end = at + HEADER + length + CRC;
        if (end > png.size()) break;
        if (std::memcmp(png.data() + at + 4, "iCCP", 4) == 0) {
            if (!stripped) out.reserve(png.size());
            out.insert(out.end(), png.begin() + std::ptrdiff_t(kept), png.begin() + std::ptrdiff_t(at));
            kept = std::size_t(end);
            stripped = true;
        }
        at = std::size_t(end);
    }
    if (!stripped) return {};
    out.insert(out.end(), png.begin() + std::ptrdiff_t(kept), png.end());
    return out;
}

} // namespace tessera::loaders::image
