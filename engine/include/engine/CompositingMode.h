// CompositingMode: per-fragment operations of M3G 1.1 (blending preset, alpha
// threshold, depth test and write, colour and alpha write, depth offset), plus
// the M3G 2.0 depth function. Blending presets map onto GLES factors in
// src/render/AppearanceCompiler.cpp.
#pragma once

#include <engine/Object3D.h>

namespace tessera {

class CompositingMode : public Object3D {
public:
    enum Blending {
        ALPHA = 64, ALPHA_ADD = 65, MODULATE = 66, MODULATE_X2 = 67, REPLACE = 68,
        // M3G 2.0's presets (factors in AppearanceCompiler.cpp and docs/fragment-ops.md)
        ADD = 69, ALPHA_PREMULTIPLIED = 70, ALPHA_DARKEN = 71, MODULATE_INV = 72
    };
    enum DepthFunc { NEVER = 512, LESS, EQUAL, LEQUAL, GREATER, NOTEQUAL, GEQUAL, ALWAYS };

    void setBlending(Blending b) { blending_ = b; touch(); }
    Blending getBlending() const noexcept { return blending_; }
    /// Fragments with alpha < threshold are discarded (GEQUAL test). Expects [0, 1].
    void setAlphaThreshold(float t);
    float getAlphaThreshold() const noexcept { return alphaThreshold_; }
    void setDepthTestEnable(bool on) { depthTest_ = on; touch(); }
    bool isDepthTestEnabled() const noexcept { return depthTest_; }
    void setDepthWriteEnable(bool on) { depthWrite_ = on; touch(); }
    bool isDepthWriteEnabled() const noexcept { return depthWrite_; }
    void setDepthFunc(DepthFunc f) { depthFunc_ = f; touch(); }
    DepthFunc getDepthFunc() const noexcept { return depthFunc_; }
    void setColorWriteEnable(bool on) { colorWrite_ = on; touch(); }
    bool isColorWriteEnabled() const noexcept { return colorWrite_; }
    void setAlphaWriteEnable(bool on) { alphaWrite_ = on; touch(); }
    bool isAlphaWriteEnabled() const noexcept { return alphaWrite_; }
    void setDepthOffset(float factor, float units) { offsetFactor_ = factor; offsetUnits_ = units; touch(); }
    float getDepthOffsetFactor() const noexcept { return offsetFactor_; }
    float getDepthOffsetUnits() const noexcept { return offsetUnits_; }

private:
    Blending blending_ = REPLACE;
    DepthFunc depthFunc_ = LEQUAL;
    float alphaThreshold_ = 0.0f;
    bool depthTest_ = true, depthWrite_ = true, colorWrite_ = true, alphaWrite_ = true;
    float offsetFactor_ = 0.0f, offsetUnits_ = 0.0f;
};

} // namespace tessera
