// AppearanceCompiler: an Appearance (and the frame's lights and fog) → the
// rasterizer's PipelineState and the appearance-dependent Uniforms. This is
// where M3G's objects meet GLES state: blending presets become factors, the
// alpha threshold an alpha test, PolygonMode the cull/winding/shading state.
// Called by Graphics3D for every render item.
#pragma once

#include "render/GeometryCache.h"
#include "render/LightCollector.h"

#include <engine/Appearance.h>
#include <engine/Graphics3D.h>

#include <rasterizer/DrawCommand.h>

#include <vector>

namespace tessera::render {

struct CompiledAppearance {
    rast::PipelineState state;
    rast::Uniforms uniforms; ///< everything but the matrices and the current colour
    /// Texture unit u reads texture-coordinate set coordSet[u] of the vertex buffer.
    std::array<int, rast::MAX_TEXTURE_UNITS> coordSet{};
};

/// `lights`: this frame's lights (already filtered by scope by the caller);
/// `sceneFog`: the World's default fog (may be null); `quality`: Graphics3D's.
CompiledAppearance compileAppearance(const Appearance& appearance, const std::vector<const CollectedLight*>& lights,
                                     const Fog* sceneFog, const RenderQuality& quality, GeometryCache& geometry);

} // namespace tessera::render
