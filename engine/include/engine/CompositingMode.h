// CompositingMode: per-fragment operations of M3G 1.1 (blending preset, alpha
// threshold, depth test and write, colour and alpha write, depth offset), plus
// M3G 2.0's depth function, Blender and Stencil, and two Tessera additions the
// glTF mapping needs (GLTF-MAPPING.md §2 compositingMode): a logic op, a
// scissor rectangle, an alpha test with any compare function and per-channel
// colour write masks (GLES 1.1's glAlphaFunc and glColorMask). Presets and Blenders map onto GLES state in
// src/render/AppearanceCompiler.cpp.
#pragma once

#include <engine/Blender.h>
#include <engine/Stencil.h>

#include <array>

namespace tessera {

class CompositingMode : public Object3D {
public:
    enum Blending {
        ALPHA = 64, ALPHA_ADD = 65, MODULATE = 66, MODULATE_X2 = 67, REPLACE = 68,
        // M3G 2.0's presets (factors in AppearanceCompiler.cpp and docs/fragment-ops.md)
        ADD = 69, ALPHA_PREMULTIPLIED = 70, ALPHA_DARKEN = 71, MODULATE_INV = 72
    };
    /// The compare functions of the depth test and the alpha test, in GL's order.
    enum CompareFunc { NEVER = 512, LESS, EQUAL, LEQUAL, GREATER, NOTEQUAL, GEQUAL, ALWAYS };
    using DepthFunc = CompareFunc; ///< M3G 2.0's name, as setDepthFunc() takes it

    void setBlending(Blending b) { blending_ = b; touch(); }
    Blending getBlending() const noexcept { return blending_; }
    /// M3G's alpha test: fragments with alpha < t are discarded, i.e. setAlphaTest(GEQUAL, t),
    /// except that t = 0 (the default) is ALWAYS, no test. Expects t in [0, 1]
    /// (IllegalArgument otherwise).
    void setAlphaThreshold(float t);
    /// The alpha test's reference value (M3G's threshold for a GEQUAL test).
    float getAlphaThreshold() const noexcept { return alphaRef_; }
    /// Tessera (glAlphaFunc): a fragment passes when alpha `func` ref, both alpha and ref
    /// quantised to 8 bits as the rasterizer stores them. ALWAYS is no test. Expects func
    /// NEVER … ALWAYS and ref in [0, 1] (IllegalArgument otherwise).
    void setAlphaTest(CompareFunc func, float ref);
    CompareFunc getAlphaFunc() const noexcept { return alphaFunc_; }
    void setDepthTestEnable(bool on) { depthTest_ = on; touch(); }
    bool isDepthTestEnabled() const noexcept { return depthTest_; }
    void setDepthWriteEnable(bool on) { depthWrite_ = on; touch(); }
    bool isDepthWriteEnabled() const noexcept { return depthWrite_; }
    void setDepthFunc(DepthFunc f) { depthFunc_ = f; touch(); }
    DepthFunc getDepthFunc() const noexcept { return depthFunc_; }
    /// M3G: writes (or keeps) red, green and blue together; alpha is left as it is.
    void setColorWriteEnable(bool on) { colorMask_[0] = colorMask_[1] = colorMask_[2] = on; touch(); }
    /// True when red, green and blue are all written.
    bool isColorWriteEnabled() const noexcept { return colorMask_[0] && colorMask_[1] && colorMask_[2]; }
    /// M3G: writes (or keeps) alpha; the colour channels are left as they are.
    void setAlphaWriteEnable(bool on) { colorMask_[3] = on; touch(); }
    bool isAlphaWriteEnabled() const noexcept { return colorMask_[3]; }
    /// Tessera (glColorMask): which of red, green, blue and alpha are written; a masked
    /// channel keeps the target's value. Default all true.
    void setColorWriteMask(bool r, bool g, bool b, bool a) { colorMask_ = {r, g, b, a}; touch(); }
    /// R, G, B, A.
    const std::array<bool, 4>& getColorWriteMask() const noexcept { return colorMask_; }
    void setDepthOffset(float factor, float units) { offsetFactor_ = factor; offsetUnits_ = units; touch(); }
    float getDepthOffsetFactor() const noexcept { return offsetFactor_; }
    float getDepthOffsetUnits() const noexcept { return offsetUnits_; }

    /// M3G 2.0: explicit factors and equations replacing the preset (null: the preset).
    void setBlender(Ref<Blender> b) { blender_ = std::move(b); touch(); }
    const Ref<Blender>& getBlender() const noexcept { return blender_; }
    /// M3G 2.0: the stencil test (null: off, and no stencil plane is needed).
    void setStencil(Ref<Stencil> s) { stencil_ = std::move(s); touch(); }
    const Ref<Stencil>& getStencil() const noexcept { return stencil_; }

    /// GLES 1.1's 16 logic operations (glLogicOp); LOGIC_NONE (the default) is off.
    /// When on, it replaces blending (§4.1.9).
    enum LogicOp {
        LOGIC_NONE = -1, LOGIC_CLEAR = 0, LOGIC_AND, LOGIC_AND_REVERSE, LOGIC_COPY, LOGIC_AND_INVERTED,
        LOGIC_NOOP, LOGIC_XOR, LOGIC_OR, LOGIC_NOR, LOGIC_EQUIV, LOGIC_INVERT, LOGIC_OR_REVERSE,
        LOGIC_COPY_INVERTED, LOGIC_OR_INVERTED, LOGIC_NAND, LOGIC_SET
    };
    void setLogicOp(LogicOp op);
    LogicOp getLogicOp() const noexcept { return logicOp_; }

    /// A scissor rectangle in target pixels, origin top-left (x, y, width, height);
    /// width or height 0 with `enabled` false (the default) is no scissor. Expects
    /// width, height ≥ 0.
    void setScissor(bool enabled, int x = 0, int y = 0, int width = 0, int height = 0);
    bool isScissorEnabled() const noexcept { return scissorEnabled_; }
    const std::array<int, 4>& getScissor() const noexcept { return scissor_; }

    std::vector<Object3D*> getReferences() const override;

    /// A copy sharing the Blender and the Stencil (Object3D::duplicate()).
    Ref<Object3D> duplicate() const override;

private:
    Blending blending_ = REPLACE;
    DepthFunc depthFunc_ = LEQUAL;
    CompareFunc alphaFunc_ = ALWAYS;
    float alphaRef_ = 0.0f;
    bool depthTest_ = true, depthWrite_ = true;
    std::array<bool, 4> colorMask_{true, true, true, true};
    float offsetFactor_ = 0.0f, offsetUnits_ = 0.0f;
    Ref<Blender> blender_;
    Ref<Stencil> stencil_;
    LogicOp logicOp_ = LOGIC_NONE;
    bool scissorEnabled_ = false;
    std::array<int, 4> scissor_{0, 0, 0, 0};
};

} // namespace tessera
