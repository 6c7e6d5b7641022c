// SortKey: the 64-bit order of the render queue (M3G's layers, Nokia's
// opaque-before-blended rule, then what helps speed or depth order).
//
//    63        57 56 55                                              0
//   +------------+--+-------------------------------------------------+
//   | layer+64   |B | B=0: zero (32)                   submitIndex (23) |
//   |  (7 bits)  |  | B=1: depth ↓ back to front (32)  submitIndex (23) |
//   +------------+--+-------------------------------------------------+
//   |  correctness                                                     |
//
// Every field is correctness here. GLTF-MAPPING.md §1 fixes the draw order of
// opaque primitives as the traversal order (it decides LEQUAL ties), so opaque
// items keep submitIndex order; blended ones go far to near by the eye-space z
// of the centre of each primitive's bounding box, stable (submitIndex breaks ties).
// A state-sorting optimisation for opaque items must keep tie-free results only.
#pragma once

#include <bit>
#include <cstdint>
#include <cstring>

namespace tessera::render {

/// Monotone map of a float onto uint32 (order-preserving for all non-NaN floats).
inline std::uint32_t orderedBits(float f) noexcept {
    if (f != f) f = 0.0f; // NaN: sort as 0 so the order stays total
    const std::uint32_t u = std::bit_cast<std::uint32_t>(f);
    return (u & 0x80000000u) ? ~u : (u | 0x80000000u);
}

/// `distance` is the eye-space distance along the view direction (−z_eye).
inline std::uint64_t makeSortKey(int layer, bool blended, float distance, std::uint32_t submitIndex) noexcept {
    const std::uint64_t l = static_cast<std::uint64_t>(layer + 64) & 0x7f;
    const std::uint32_t d = blended ? ~orderedBits(distance) : 0u; // back to front
    return (l << 57) | (std::uint64_t(blended) << 56) | (std::uint64_t(d) << 23) |
           (submitIndex & 0x7fffffu);
}

} // namespace tessera::render
