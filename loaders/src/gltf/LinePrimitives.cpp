// Points and line modes as lists (see LinePrimitives.h).
#include "LinePrimitives.h"

namespace tessera::loaders::gltf {

std::vector<std::uint32_t> pointOrLineList(int mode, const std::vector<std::uint32_t>& sequence, bool& dropped) {
    dropped = false;
    const std::size_t n = sequence.size();
    if (mode == 0) return sequence;
    if (mode == 1) {
        dropped = n % 2 != 0;
        return std::vector<std::uint32_t>(sequence.begin(), sequence.begin() + std::ptrdiff_t(n / 2 * 2));
    }
    std::vector<std::uint32_t> out;
    if (n < 2) return out;
    out.reserve(2 * n);
    for (std::size_t i = 0; i + 1 < n; ++i) {
        out.push_back(sequence[i]);
        out.push_back(sequence[i + 1]);
    }
    // LINE_LOOP closes with (last, first).
    if (mode == 2) {
        out.push_back(sequence[n - 1]);
        out.push_back(sequence[0]);
    }
    return out;
}

} // namespace tessera::loaders::gltf
