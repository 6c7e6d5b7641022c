// AccessorReader: a glTF accessor's elements copied out of its (possibly strided,
// interleaved) bufferView into a tight array of the accessor's own component
// type, with sparse substitution applied, every byte range checked against the
// buffer's actual data. Little-endian hosts only (glTF data is little-endian).
#pragma once

#include "GltfContext.h"

#include <cstdint>
#include <span>
#include <vector>

namespace tessera::loaders::gltf {

struct AccessorData {
    int index = -1;
    int componentType = 0; ///< GL enum: 5120 BYTE … 5126 FLOAT
    int components = 0;    ///< 1 for SCALAR … 4 for VEC4 (matrices: 4, 9, 16)
    bool normalized = false;
    std::size_t count = 0;
    std::vector<std::uint8_t> bytes; ///< count × components × componentSize()

    int componentSize() const noexcept;
    std::size_t elementSize() const noexcept { return std::size_t(components) * std::size_t(componentSize()); }
    /// Component c of element i as a float; normalized integers as glTF defines them.
    float get(std::size_t i, int c) const noexcept;
    /// Element i of a SCALAR unsigned accessor.
    std::uint32_t getUnsigned(std::size_t i) const noexcept;
};

/// Reads accessor `index` (validated by GltfValidate); `usagePath` names where it
/// is used, for errors found only now (sparse indices).
AccessorData readAccessor(const Context& ctx, int index);

/// The whole of bufferView `view` (its EXT_meshopt_compression bytes when it has
/// them), checked against its buffer's data; errors name `path`.
std::span<const std::uint8_t> bufferViewBytes(const Context& ctx, int view, const std::string& path);

/// Reads an index accessor: every index must be < vertexCount, else Malformed
/// at `primitivePath`/indices naming the accessor.
std::vector<std::uint32_t> readIndices(const Context& ctx, int accessor, std::size_t vertexCount,
                                       const std::string& primitivePath);

} // namespace tessera::loaders::gltf
