// Mesa (OSMesa, Gallium llvmpipe or softpipe) as an independent reference for the
// rasterizer: it takes the same inputs as rast::Rasterizer — a target in our
// layouts (TargetImage) and a list of operations (viewport, clear, draw) — and
// renders them through legacy fixed-function desktop GL into a framebuffer object
// whose attachments have the target's exact formats, then reads the result back
// into our layouts (our row 0 is the top row, GL's the bottom one).
//
// Colour attachments: RGBA8, RGB8, RGB565, RGBA4 (our RGBA4444), RGB5_A1 (our
// RGBA5551), LUMINANCE8 (our L8: GL writes the fragment's R and reads
// (L, L, L, 1), as we do) and ALPHA8 (A8), all colour-renderable in Mesa's
// compatibility profile. Depth: D16, D24S8, D32F, D32FS8. Upload and read-back
// use the client types whose bytes are our layouts (GL_UNSIGNED_SHORT_5_6_5 etc.
// for the native 16-bit words), so they are copies; checkColorFormat() queries
// the bits Mesa actually stores.
//
// What maps onto GL here: matrices, culling and winding, shade model, polygon
// offset, user clip planes, lighting (GL_RESCALE_NORMAL too), texture units
// (2D and cube maps, the five environments and GL_COMBINE, texture-coordinate
// generation: our one mode per unit on s, t, r, q as TextureUnitState says), fog (per vertex as the FASTEST hint), points and
// lines, scissor, the multisample operations (GL_MULTISAMPLE,
// SAMPLE_ALPHA_TO_COVERAGE, SAMPLE_ALPHA_TO_ONE, SAMPLE_COVERAGE: no-ops here,
// as a TargetImage is single-sampled and so are we with samples = 1), alpha
// test, two-sided stencil, depth, blending, logic op, colour mask. Not mappable,
// so refused with std::invalid_argument: dithering (its patterns are the
// implementation's), per-pixel lighting, radial fog distance (not mapped),
// OES_point_size_array streams, scales other than 1, 2, 4, DOT3 or colour
// operands in the alpha combiner, sphere/reflection/normal-map texgen together
// with a texCoord stream (GL would read its r, q) and indices out of range (Tessera drops such
// primitives, GL's behaviour is undefined).
//
// One process has one OSMesa screen (the driver is picked by GALLIUM_DRIVER when
// the first context is made), so tests keep one MesaReference for the process.
#pragma once

#include "mesa/TargetImage.h"

#include <rasterizer/Rasterizer.h>

#include <array>
#include <memory>
#include <span>
#include <string>
#include <variant>

namespace tessera::test::mesa {

/// One step of a frame, as the Rasterizer facade takes them.
using Operation = std::variant<rast::Viewport, rast::ClearParams, rast::DrawCommand>;

/// The storage Mesa chose for one of our formats.
struct FormatCheck {
    bool exact = false;      ///< Mesa stores exactly our bits, so the format can be compared
    std::string description; ///< e.g. "RGBA8: Mesa stores R8 G8 B8 A8 (exact)"
};

class MesaReference {
public:
    /// Creates the OSMesa context (compatibility profile). On failure throws std::runtime_error.
    MesaReference();
    ~MesaReference();
    MesaReference(const MesaReference&) = delete;
    MesaReference& operator=(const MesaReference&) = delete;

    /// GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
    const std::string& renderer() const noexcept;
    /// The Gallium driver: the first word of the renderer ("llvmpipe", "softpipe").
    std::string driver() const;

    /// Whether Mesa renders the format with exactly our bit depths.
    FormatCheck checkColorFormat(ColorFormat format);
    FormatCheck checkDepthFormat(rast::DepthFormat format);

    /// Uploads `target`, runs `operations` in order (the viewport starts as the
    /// whole target) and reads the result back into `target`.
    /// On a GL error, or an input GL cannot express, throws (std::runtime_error,
    /// std::invalid_argument) with the reason.
    void render(TargetImage& target, std::span<const Operation> operations);

    /// GL_VERSION, e.g. "4.5 (Compatibility Profile) Mesa 22.3.6".
    std::string version() const;

    // --- Timed frames (benchmarks) ------------------------------------------------
    // render() uploads the target, creates the textures and reads the result back
    // on every call, which a renderer's time must not include. Here that work is
    // done once around any number of frames:
    //
    //     mesa.beginFrames(target, operations);  // checks, uploads target and textures
    //     mesa.drawFrame();                      // the operations, then glFinish()
    //     ...                                    // (time each drawFrame())
    //     mesa.endFrames(target);                // reads the last frame back
    //
    // Each frame runs the same operations with the same per-draw GL state setting
    // as render(), so a frame draws exactly what render() would (given that the
    // operations start with clears covering what they draw).

    /// Starts timed frames of `operations` into `target`. It draws the operations
    /// once, untimed — which checks every draw as render() does (indices in range
    /// included), uploads every bound texture and lets llvmpipe compile its code for
    /// these states — then uploads the target, so that drawFrame() only draws.
    /// `target` and `operations` must stay alive and unchanged until endFrames().
    /// Throws as render() does; a previous unfinished series is ended first
    /// (without a read-back).
    void beginFrames(const TargetImage& target, std::span<const Operation> operations);
    /// One frame: the viewport reset to the whole target, the operations in order,
    /// then glFinish(), so it returns when the frame is rendered.
    /// Expects beginFrames() (throws std::logic_error otherwise).
    void drawFrame();
    /// Reads the last frame back into `target` (the one given to beginFrames()) and
    /// frees the textures. Expects beginFrames() (throws std::logic_error otherwise).
    void endFrames(TargetImage& target);

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

} // namespace tessera::test::mesa
