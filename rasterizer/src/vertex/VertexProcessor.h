// VertexProcessor: the per-vertex half of the GLES 1.1 pipeline (§2.10–§2.12),
// run on the thread that calls Rasterizer::draw(): model-view and projection
// transforms, the normal transform, lighting (Lighting.h) or the colour stream,
// texture matrices, and the eye distance for fog. Every vertex of the draw's
// vertex range is processed once into a reused buffer; primitive assembly,
// clipping and setup happen afterwards on that buffer. Does not clip or cull.
#pragma once

#include "vertex/Lighting.h"
#include "vertex/ShadedVertex.h"

#include <rasterizer/DrawCommand.h>

#include <vector>

namespace tessera::rast {

class VertexProcessor {
public:
    /// Processes vertices [0, vertexCount) of `cmd`. `activeUnits[u]` says which
    /// texture units need coordinates. Returns the shaded vertices (valid until
    /// the next call).
    const ShadedVertex* process(const DrawCommand& cmd, const bool activeUnits[MAX_TEXTURE_UNITS]);

private:
    std::vector<ShadedVertex> mVertices;
    LightingSetup mLighting;
};

} // namespace tessera::rast
