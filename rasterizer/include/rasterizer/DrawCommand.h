// One draw call: state, uniforms, vertex streams and an index range.
// Vertex data is read during Rasterizer::draw() only (vertices are transformed
// and lit there); textures are kept alive by the Uniforms' shared pointers.
#pragma once

#include <rasterizer/PipelineState.h>
#include <rasterizer/Uniforms.h>

#include <array>
#include <cstdint>

namespace tessera::rast {

/// A float vertex attribute. Components missing from the stream take GL's
/// defaults (0, 0, 0, 1).
struct VertexStream {
    const float* data = nullptr; ///< null: attribute absent
    int components = 0;          ///< 1–4
    int stride = 0;              ///< floats from one vertex to the next; 0 = components
};

struct VertexInput {
    int vertexCount = 0;         ///< every stream holds at least this many vertices
    VertexStream position;       ///< object space, 2–4 components (required)
    VertexStream normal;         ///< 3 components; absent: Uniforms::normal
    VertexStream color;          ///< 3–4 components, RGBA in [0, 1]; absent: Uniforms::color
    std::array<VertexStream, MAX_TEXTURE_UNITS> texCoords{}; ///< (s, t, r, q) per unit
    VertexStream pointSize;      ///< OES_point_size_array: 1 component; absent: Uniforms::pointSize
};

struct DrawCommand {
    PipelineState state{};
    Uniforms uniforms{};
    VertexInput vertices{};
    Primitive primitive = Primitive::Triangles;
    /// Index list. Null: vertices [0, vertexCount) in order. A primitive that
    /// names an index ≥ vertexCount is dropped (and counted), never read.
    const std::uint32_t* indices = nullptr;
    int indexCount = 0;          ///< with indices null: number of vertices drawn
};

} // namespace tessera::rast
