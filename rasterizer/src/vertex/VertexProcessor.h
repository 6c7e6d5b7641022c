// VertexProcessor: the per-vertex half of the GLES 1.1 pipeline (§2.10–§2.12),
// run on the thread that calls Rasterizer::draw(): model-view and projection
// transforms, the normal transform, lighting (Lighting.h) or the colour stream,
// texture matrices, and the eye distance for fog. Every vertex of the draw's
// vertex range is processed once into a reused buffer; primitive assembly,
// clipping and setup happen afterwards on that buffer. Does not clip or cull.
//
// begin() prepares a draw (lighting constants, the normal matrix) on the
// calling thread; run(first, last) then processes a range of vertices and only
// reads what begin() prepared, so disjoint ranges may run on different worker
// threads at once (the Rasterizer does so for large draws).
#pragma once

#include "vertex/Lighting.h"
#include "vertex/ShadedVertex.h"

#include <rasterizer/DrawCommand.h>

#include <vector>

namespace tessera::rast {

class VertexProcessor {
public:
    /// Prepares `cmd` (which must outlive the run() calls). `activeUnits[u]` says
    /// which texture units need coordinates.
    void begin(const DrawCommand& cmd, const bool activeUnits[MAX_TEXTURE_UNITS]);
    /// Processes vertices [first, last) of the prepared draw.
    void run(int first, int last) noexcept;
    /// The shaded vertices, valid until the next begin().
    const ShadedVertex* vertices() const noexcept { return mVertices.data(); }
    int vertexCount() const noexcept { return static_cast<int>(mVertices.size()); }

    /// begin() and run() over every vertex, on this thread.
    const ShadedVertex* process(const DrawCommand& cmd, const bool activeUnits[MAX_TEXTURE_UNITS]) {
        begin(cmd, activeUnits);
        run(0, vertexCount());
        return vertices();
    }

private:
    std::vector<ShadedVertex> mVertices;
    LightingSetup mLighting;
    const DrawCommand* mCmd = nullptr;
    bool mActive[MAX_TEXTURE_UNITS] = {};
    float mNormalMatrix[3][3] = {};
};

} // namespace tessera::rast
