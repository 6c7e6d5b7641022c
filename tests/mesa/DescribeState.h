// Readable text of a draw's state, for the messages of failed comparisons: every
// per-fragment operation with its enums by name and its values, one stage a
// line, only what is enabled (plus the defaults that matter when they are not);
// the matrices when not the identity, and with lighting on the whole lighting
// state (flags, light model, material, every light that is on).
#pragma once

#include <rasterizer/Rasterizer.h>

#include <string>

namespace tessera::test::mesa {

const char* name(rast::CompareFunc f) noexcept;
const char* name(rast::StencilOp op) noexcept;
const char* name(rast::BlendFactor f) noexcept;
const char* name(rast::BlendEquation e) noexcept;
const char* name(rast::LogicOp op) noexcept;

/// The state of a draw, several lines, each indented by `indent`.
std::string describe(const rast::PipelineState& state, const rast::Uniforms& uniforms,
                     const std::string& indent = "  ");
/// A clear, one line.
std::string describe(const rast::ClearParams& clear);

} // namespace tessera::test::mesa
