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
    for (int k = 0; k < 3; ++k)
        for (int l = 0; l < BLOCK_LANES; ++l) step[k][l] = tri.edge[k].a * (l & 3) + tri.edge[k].b * (l >> 2);
    std::uint64_t shaded = 0;
    const hn::ScalableTag<std::int64_t> di;
    traverseTriangleBlocks(tri.edge, edgesFitInt32(tri.edge), r, [&](int x0, int y0, unsigned mask) {
        b.x0 = x0;
        b.y0 = y0;
        b.live = mask;
        shaded += static_cast<std::uint64_t>(std::popcount(mask));
        for (int k = 0; k < 3; ++k) {
            const auto base = hn::Set(di, tri.edge[k].at(x0, y0));
            for (int i = 0; i < BLOCK_LANES; i += static_cast<int>(hn::Lanes(di)))
                hn::Store(hn::Add(base, hn::Load(di, step[k] + i)), di, b.edge[k] + i);
        }
        for (int s = 0; s < chain.count; ++s)
            if (!chain.stages[s].fn(b, chain.stages[s].arg)) break;
    });
    counters.shaded += shaded;
    counters.written += b.written;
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
    if (k.color) c.add(&StageInterpolate);
    if (k.color) {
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
        if (k.hasColor()) c.add(&StageColorOut);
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
