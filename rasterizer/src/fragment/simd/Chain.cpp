// The chain of a FragmentKey and the walk of a triangle's blocks through it
// (see Chain.h, Block.h). Per-target compilation as in ChainShade.cpp.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "fragment/simd/Chain.cpp"
#include <hwy/foreach_target.h> // IWYU pragma: keep

#include "fragment/simd/Chain.h"
#include "fragment/simd/ChainStages-inl.h"

#include <hwy/highway.h>

#include <string>

HWY_BEFORE_NAMESPACE();
namespace tessera::rast::HWY_NAMESPACE {

namespace hn = hwy::HWY_NAMESPACE;

namespace {

/// coverPartial4 on vectors where the int32 proof of TriangleTraversal.h
/// holds: each undecided edge's sixteen values anchor + a·i + b·j, one vector
/// compare each; the int64 case stays scalar.
struct VectorCover {
    const std::int32_t (*step)[BLOCK_LANES]; ///< a·i + b·j per edge and lane, int32 (the proof's bound)
    unsigned operator()(const EdgeFunction (&edge)[3], unsigned edgeMask, int x0, int y0, bool int32Edges) const noexcept {
        if (!int32Edges) return traversal::coverPartial4<std::int64_t>(edge, edgeMask, x0, y0);
        const hn::ScalableTag<std::int32_t> di;
        unsigned covered = 0xFFFFu;
        for (int k = 0; k < 3; ++k) {
            if (!(edgeMask & (1u << k))) continue;
            const auto anchor = hn::Set(di, static_cast<std::int32_t>(edge[k].at(x0, y0) + edge[k].bias));
            unsigned bits = 0;
            for (int i = 0; i < BLOCK_LANES; i += static_cast<int>(hn::Lanes(di)))
                bits |= MaskBits(di, hn::Not(hn::Lt(hn::Add(anchor, hn::Load(di, step[k] + i)), hn::Zero(di))), i);
            covered &= bits;
        }
        return covered;
    }
};

/// Scans `tri` over r in 4×4 blocks and runs each through the program's chain.
void RasterizeChain(const SetupTriangle& tri, const DrawState& ds, const PixelRect& r, const Surfaces& target,
                    FragmentCounters& counters) {
    const Chain& chain = ds.program->chain;
    Block b;
    b.tri = &tri;
    b.ds = &ds;
    b.target = &target;
    // E at each lane relative to the block's corner: a·i + b·j (int64, exact).
    alignas(64) std::int64_t step[3][BLOCK_LANES];
    alignas(64) std::int32_t step32[3][BLOCK_LANES];
    const bool int32Edges = edgesFitInt32(tri.edge);
#if HWY_TARGET == HWY_SCALAR // one-lane vectors have no halves
    for (int k = 0; k < 3; ++k)
        for (int l = 0; l < BLOCK_LANES; ++l) {
            step[k][l] = tri.edge[k].a * (l & 3) + tri.edge[k].b * (l >> 2);
            step32[k][l] = static_cast<std::int32_t>(step[k][l]); // used only with int32Edges
        }
#else
    if (int32Edges) {
        // |a·i + b·j| ≤ 3·(|a| + |b|) < 2^31 (edgesFitInt32): int32 vectors, widened for the edge rows.
        const hn::ScalableTag<std::int32_t> d32;
        const hn::Rebind<std::int64_t, hn::Half<decltype(d32)>> d64;
        alignas(64) static constexpr std::int32_t I[BLOCK_LANES] = {0, 1, 2, 3, 0, 1, 2, 3, 0, 1, 2, 3, 0, 1, 2, 3};
        alignas(64) static constexpr std::int32_t J[BLOCK_LANES] = {0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2, 3, 3, 3, 3};
        for (int k = 0; k < 3; ++k) {
            const auto a = hn::Set(d32, static_cast<std::int32_t>(tri.edge[k].a));
            const auto e = hn::Set(d32, static_cast<std::int32_t>(tri.edge[k].b));
            for (int i = 0; i < BLOCK_LANES; i += static_cast<int>(hn::Lanes(d32))) {
                const auto v = hn::Add(hn::Mul(a, hn::Load(d32, I + i)), hn::Mul(e, hn::Load(d32, J + i)));
                hn::Store(v, d32, step32[k] + i);
                hn::Store(hn::PromoteTo(d64, hn::LowerHalf(v)), d64, step[k] + i);
                hn::Store(hn::PromoteTo(d64, hn::UpperHalf(hn::Half<decltype(d32)>(), v)), d64,
                          step[k] + i + hn::Lanes(d32) / 2);
            }
        }
    } else {
        for (int k = 0; k < 3; ++k)
            for (int l = 0; l < BLOCK_LANES; ++l) step[k][l] = tri.edge[k].a * (l & 3) + tri.edge[k].b * (l >> 2);
    }
#endif
    PrepareInterpolation(b);
    std::uint64_t shaded = 0;
    const hn::ScalableTag<std::int64_t> di;
    // Whether any stage reads the edge rows (interpolation; WriteScalar passes them on).
    const bool edges = ds.varyingCount > 0 || ds.key.stencil || ds.key.depthTest() || ds.key.depthWrite ||
                       ds.key.samples > 1;
    traverseTriangleBlocks(tri.edge, int32Edges, r, [&](int x0, int y0, unsigned mask) {
        b.x0 = x0;
        b.y0 = y0;
        b.live = mask;
        shaded += static_cast<std::uint64_t>(std::popcount(mask));
        if (edges) { // (not with nothing interpolated: a flat colour, no depth)
            for (int k = 0; k < 3; ++k) {
                const auto base = hn::Set(di, tri.edge[k].at(x0, y0));
                for (int i = 0; i < BLOCK_LANES; i += static_cast<int>(hn::Lanes(di)))
                    hn::Store(hn::Add(base, hn::Load(di, step[k] + i)), di, b.edge[k] + i);
            }
        }
        for (int s = 0; s < chain.count; ++s)
            if (!chain.stages[s].fn(b, chain.stages[s].arg)) break;
    }, VectorCover{step32});
    counters.shaded += shaded;
    counters.written += b.written;
}

StageFn colorOutStage(ColorFormat f) noexcept {
    switch (f) {
    case ColorFormat::RGB8: return &StageColorOut<ColorFormat::RGB8>;
    case ColorFormat::RGB565: return &StageColorOut<ColorFormat::RGB565>;
    case ColorFormat::RGBA4444: return &StageColorOut<ColorFormat::RGBA4444>;
    case ColorFormat::RGBA5551: return &StageColorOut<ColorFormat::RGBA5551>;
    case ColorFormat::L8: return &StageColorOut<ColorFormat::L8>;
    case ColorFormat::A8: return &StageColorOut<ColorFormat::A8>;
    case ColorFormat::RGBA8:
    default: return &StageColorOut<ColorFormat::RGBA8>;
    }
}

} // namespace

/// The stages of key's state in GLES 1.1 order (FragmentProgram.h's list).
bool BuildChain(FragmentProgram& program) {
    const FragmentKey& k = program.key;
    if (k.sampleCoverage) return false;
    Chain c;
    const bool depthStage = k.depthTest() || k.depthWrite;
    const bool scalarWrite = k.samples > 1;
    // Early depth: with nothing between shading and the depth test that can
    // reject a fragment (alpha test) or that must see it first (stencil), the
    // test and write move ahead of interpolation — the same pixels, the same
    // values (depth depends on nothing later), but blocks hidden behind what is
    // drawn end before they are shaded.
    const bool earlyDepth = depthStage && !scalarWrite && !k.alphaTest() && !k.stencil;
    if (depthStage || k.stencil) c.add(&StageInterpolateDepth);
    if (earlyDepth) c.add(&StageDepth);
    if (k.color) {
        c.add(&StageInterpolate);
        c.add(k.smooth ? &StageColorSmooth : &StageColorFlat);
        if (k.perPixelLighting) c.add(&StageLighting);
        bool combine = false;
        for (int u = 0; u < MAX_TEXTURE_UNITS; ++u)
            combine = combine || (k.textured(u) && k.texEnv[u] == static_cast<std::uint8_t>(TexEnvMode::Combine));
        if (combine) c.add(&StagePrimary);
        for (int u = 0; u < MAX_TEXTURE_UNITS; ++u) {
            if (!k.textured(u)) continue;
            if (k.cube(u)) {
                c.add(&StageTexCoordCube, u);
                c.add(&StageSampleCube, u);
            } else {
                c.add(&StageTexCoord2D, u);
                c.add(&StageSample2D, u);
            }
            c.add(k.texEnv[u] == static_cast<std::uint8_t>(TexEnvMode::Combine) ? &StageCombine : &StageTexEnv, u);
        }
        if (k.fog != 0) c.add(&StageFog);
    }
    if (k.alphaTest()) c.add(&StageAlphaTest);
    if (scalarWrite) {
        c.add(&StageWriteScalar);
    } else {
        if (k.stencil) c.add(&StageStencilDepth);
        else if (depthStage && !earlyDepth) c.add(&StageDepth);
        c.add(&StageCountWritten);
        if (k.hasColor()) c.add(colorOutStage(static_cast<ColorFormat>(k.colorFormat)));
    }
    static const std::string name = std::string("simd:") + hwy::TargetName(HWY_TARGET);
    program.chain = c;
    program.rasterize = &RasterizeChain;
    program.instance = name.c_str();
    return true;
}

} // namespace tessera::rast::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace tessera::rast {

HWY_EXPORT(BuildChain);

namespace {
std::int64_t gChainTarget = 0; ///< 0: the best supported (setChainTarget)
}

bool buildChain(FragmentProgram& program) {
    if (gChainTarget == 0) return HWY_DYNAMIC_DISPATCH(BuildChain)(program);
    hwy::SetSupportedTargetsForTest(gChainTarget);
    const bool built = HWY_DYNAMIC_DISPATCH(BuildChain)(program);
    hwy::SetSupportedTargetsForTest(0);
    return built;
}

std::vector<std::string> chainTargets() {
    std::vector<std::string> names;
    for (const std::int64_t t : hwy::SupportedAndGeneratedTargets()) names.emplace_back(hwy::TargetName(t));
    return names;
}

void setChainTarget(const std::string& name) {
    gChainTarget = 0;
    for (const std::int64_t t : hwy::SupportedAndGeneratedTargets())
        if (name == hwy::TargetName(t)) gChainTarget = t;
}

} // namespace tessera::rast
#endif
