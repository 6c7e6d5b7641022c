// PNG iCCP stripping: OpenImageIO 2.4 (Debian 12) overflows a heap buffer while
// decoding a malformed ICC profile from a PNG's iCCP chunk (decode_icc_profile,
// found by tests/fuzz). The importer ignores colour profiles anyway (8-bit values
// are used as stored), so PNG bytes are handed to OIIO without their iCCP chunks.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace tessera::loaders::image {

/// The PNG `png` without its iCCP chunks, or an empty vector when it has none
/// (use `png` as it is). Chunks are walked by their lengths (PNG spec §5.3); from a
/// length that runs past the end the rest is kept as it is, for libpng to refuse.
std::vector<std::uint8_t> withoutIccProfile(std::span<const std::uint8_t> png);

} // namespace tessera::loaders::image
