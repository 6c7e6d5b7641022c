// The generic fragment path (see GenericPipeline.h). Scalar, per pixel, with
// one branch per stage; the stage headers hold the spec tables.
#include "fragment/GenericPipeline.h"

#include "fragment/stages/Blend.h"
#include "fragment/stages/ColorConvert.h"
#include "fragment/stages/CompareFunc.h"
#include "fragment/stages/Fog.h"
#include "fragment/stages/TexEnv.h"
#include "format/DepthStencil.h"
#include "texture/Sampler.h"

namespace tessera::rast {

void shadeQuadGeneric(const SetupTriangle& tri, const DrawState& ds, const Surfaces& target, int x, int y,
                      const std::int64_t e[4][3], unsigned mask, FragmentCounters& counters) noexcept {
    const PipelineState& st = ds.state;
    const int nv = ds.varyingCount;
    constexpr int MAX_VARYINGS = 4 + 3 * MAX_TEXTURE_UNITS + 1;
    static_assert(MAX_VARYINGS <= 32);

    // --- Interpolation for all four pixels (helpers included) --------------------
    // Screen barycentrics λ_i = E_i / (2·area) are exact ratios of integers.
    // Depth is linear in screen space (§3.5.1); other attributes use
    // b_i = λ_i/w_i / Σ λ_j/w_j (perspective-correct, §3.5.1 eq. 3.7) unless
    // perspective correction is off.
    double depth[4];
    float var[4][MAX_VARYINGS];
    for (int p = 0; p < 4; ++p) {
        const double l0 = static_cast<double>(e[p][0]) * tri.invArea2;
        const double l1 = static_cast<double>(e[p][1]) * tri.invArea2;
        const double l2 = static_cast<double>(e[p][2]) * tri.invArea2;
        depth[p] = l0 * tri.z[0] + l1 * tri.z[1] + l2 * tri.z[2] + tri.depthOffset;
        if (nv == 0) continue;
        float b0 = static_cast<float>(l0), b1 = static_cast<float>(l1), b2 = static_cast<float>(l2);
        if (st.perspectiveCorrection) {
            b0 *= tri.invW[0];
            b1 *= tri.invW[1];
            b2 *= tri.invW[2];
            const float inv = 1.0f / (b0 + b1 + b2);
            b0 *= inv;
            b1 *= inv;
            b2 *= inv;
        }
        const float* v0 = tri.varyings;
        const float* v1 = v0 + nv;
        const float* v2 = v1 + nv;
        for (int k = 0; k < nv; ++k) var[p][k] = b0 * v0[k] + b1 * v1[k] + b2 * v2[k];
    }

    // --- Texture coordinates and λ per unit, from the quad's differences ---------
    // (§3.7.7: ρ from ∂(u, v)/∂x and ∂(u, v)/∂y; here the coarse differences
    // of the top-left pixel's row and column, as GPUs do.)
    float texS[MAX_TEXTURE_UNITS][4], texT[MAX_TEXTURE_UNITS][4], lod[MAX_TEXTURE_UNITS];
    for (int u = 0; u < MAX_TEXTURE_UNITS; ++u) {
        const int off = ds.texOffset[u];
        if (off < 0) continue;
        for (int p = 0; p < 4; ++p) {
            const float q = var[p][off + 2];
            const float iq = 1.0f / q;
            texS[u][p] = var[p][off] * iq;
            texT[u][p] = var[p][off + 1] * iq;
        }
        lod[u] = computeLod(*ds.textures[u], texS[u][1] - texS[u][0], texT[u][1] - texT[u][0],
                            texS[u][2] - texS[u][0], texT[u][2] - texT[u][0]);
    }

    const bool hasColor = target.color.pixels != nullptr;
    const bool anyColorWrite = hasColor && (st.colorWriteMask[0] || st.colorWriteMask[1] ||
                                            st.colorWriteMask[2] || st.colorWriteMask[3]);
    std::uint64_t shaded = 0, written = 0;

    for (int p = 0; p < 4; ++p) {
        if (!(mask & (1u << p))) continue;
        ++shaded;
        const int px = x + (p & 1), py = y + (p >> 1);

        // Primary colour: interpolated, or the provoking vertex's (FLAT, §2.13.7).
        float c[4];
        if (ds.colorOffset >= 0) {
            for (int k = 0; k < 4; ++k) c[k] = saturate(var[p][ds.colorOffset + k]);
        } else {
            for (int k = 0; k < 4; ++k) c[k] = tri.flatColor[k];
        }

        // Texture environments, unit by unit (§3.7.12).
        for (int u = 0; u < MAX_TEXTURE_UNITS; ++u) {
            if (ds.texOffset[u] < 0) continue;
            const TextureUnitState& unit = st.textureUnits[static_cast<std::size_t>(u)];
            float texel[4];
            sampleTexture(*ds.textures[u], unit, texS[u][p], texT[u][p], lod[u], texel);
            applyTexEnv(unit.envMode, ds.textures[u]->format(), texel, ds.envColor[u], c);
        }

        // Fog (§3.8).
        if (ds.fogOffset >= 0) {
            const float f = fogFactor(st.fog, var[p][ds.fogOffset], ds.fogStart, ds.fogEnd, ds.fogDensity);
            applyFog(f, ds.fogColor, c);
        }

        // Alpha test (§4.1.4): the reference is clamped and converted to the
        // colour buffer's fixed-point format, so compare 8-bit values.
        if (st.alphaFunc != CompareFunc::Always && !compare(st.alphaFunc, toUnorm8(c[3]), ds.alphaRef))
            continue;

        // Stencil test (§4.1.5), then the depth test: the stencil value is
        // updated by the face's fail, depth-fail or depth-pass operation, with
        // the write mask. (ref & mask) func (stored & mask); a disabled or absent
        // depth test counts as passed.
        if (ds.stencilTest) {
            const int f = tri.backFacing ? 1 : 0;
            const StencilFaceState& face = tri.backFacing ? st.stencil.back : st.stencil.front;
            const std::uint8_t stored = loadStencil(target, px, py);
            const std::uint8_t valueMask = ds.stencilValueMask[f], ref = ds.stencilRef[f];
            StencilOp op = face.depthPass;
            bool pass = compare(face.func, static_cast<std::uint8_t>(ref & valueMask),
                                static_cast<std::uint8_t>(stored & valueMask));
            if (!pass) {
                op = face.fail;
            } else if (ds.depthTest &&
                       !depthTestWrite(target.depth, px, py, depth[p], st.depthFunc, true, false)) {
                op = face.depthFail;
                pass = false;
            }
            if (op != StencilOp::Keep)
                storeStencil(target, px, py, applyStencilOp(op, stored, ref), ds.stencilWriteMask[f]);
            if (!pass) continue;
            // Passed both: write depth (M3G: even with the depth test off).
            if (ds.depthWrite) depthTestWrite(target.depth, px, py, depth[p], st.depthFunc, false, true);
        } else if ((ds.depthTest || ds.depthWrite) &&
                   !depthTestWrite(target.depth, px, py, depth[p], st.depthFunc, ds.depthTest, ds.depthWrite)) {
            // Depth test (§4.1.5). M3G's rule: depth is written when depthWrite is
            // set even if the test is disabled; without a depth plane neither
            // happens. The depth is clamped and quantized to the plane's format
            // first, so the compare is between stored values (format/DepthStencil.h).
            continue;
        }

        ++written;
        if (!anyColorWrite) continue;

        // Logic op (§4.1.9) or blending (§4.1.7), then the colour write mask (§4.2.2).
        std::uint8_t* dst = target.color.pixels + static_cast<std::size_t>(py) * target.color.rowStride +
                            static_cast<std::size_t>(px) * 4;
        if (st.logicOpEnabled) { // §4.1.9: replaces blending, on the stored bits
            for (int k = 0; k < 4; ++k)
                if (st.colorWriteMask[static_cast<std::size_t>(k)])
                    dst[k] = applyLogicOp(st.logicOp, toUnorm8(c[k]), dst[k]);
            continue;
        }
        float out[4];
        if (st.blend.enabled) {
            float s[4], d[4];
            for (int k = 0; k < 4; ++k) {
                s[k] = saturate(c[k]);
                d[k] = fromUnorm8(dst[k]);
            }
            applyBlend(st.blend, s, d, ds.blendColor, out);
        } else {
            for (int k = 0; k < 4; ++k) out[k] = c[k];
        }
        for (int k = 0; k < 4; ++k)
            if (st.colorWriteMask[static_cast<std::size_t>(k)]) dst[k] = toUnorm8(out[k]);
    }
    counters.shaded += shaded;
    counters.written += written;
}

} // namespace tessera::rast
