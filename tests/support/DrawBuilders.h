// Draw-command builders shared by the rasterizer and stability tests: positions
// given directly in clip space (identity matrices). Public rasterizer API only.
#pragma once

#include <rasterizer/DrawCommand.h>

#include <vector>

namespace tessera::test {

/// Clip-space (x, y, z, w) positions → a DrawCommand with every default state
/// except: no culling, no depth test or write, lighting off. The command points
/// into `positions4`: keep it alive until draw().
inline rast::DrawCommand makeDraw(const std::vector<float>& positions4,
                                  rast::Primitive prim = rast::Primitive::Triangles) {
    rast::DrawCommand cmd;
    cmd.state.cull = rast::CullMode::None;
    cmd.state.depthTest = false;
    cmd.state.depthWrite = false;
    cmd.vertices.vertexCount = static_cast<int>(positions4.size() / 4);
    cmd.vertices.position = {positions4.data(), 4, 0};
    cmd.primitive = prim;
    cmd.indexCount = cmd.vertices.vertexCount;
    return cmd;
}

} // namespace tessera::test
