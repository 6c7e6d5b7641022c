// The SIMD fragment chains: for a FragmentKey, the list of stages its state
// calls for (Block.h), compiled for the best instruction set this CPU has —
// AVX-512, AVX2, SSE4 or Highway's portable fallback, picked at run time — and
// the entry point that walks a triangle's 4×4 blocks through them.
// docs/performance.md says why the fragment pipeline has this shape.
#pragma once

#include "fragment/FragmentProgram.h"

#include <string>
#include <vector>

namespace tessera::rast {

/// Makes `program` run its key's chain (program.rasterize, .chain, .instance).
/// Returns false, leaving `program` as it was, for the states no chain serves
/// yet: per-sample coverage (GL_MULTISAMPLE on a multisampled target), which
/// stays with the generic program.
bool buildChain(FragmentProgram& program);

/// The instruction sets the chains are compiled for and this CPU runs, best
/// first, as Highway names them ("AVX3", "AVX2", "SSE4", "SCALAR"); and a way to
/// make buildChain() use one of them (tests: every target bit-identical).
std::vector<std::string> chainTargets();
/// Restricts buildChain() to the target named (as chainTargets() names it);
/// an empty name lifts the restriction. Not thread-safe: for tests and benchmarks.
void setChainTarget(const std::string& name);

} // namespace tessera::rast
