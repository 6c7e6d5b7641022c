// ProgramCache: one FragmentProgram per distinct FragmentKey, made on first use
// and kept for the Rasterizer's lifetime (programs are referenced by the draw
// states of frames in flight, so they are never freed or moved). A key gets
// its SIMD chain (fragment/simd/Chain.h) where one serves it, else the generic
// program. Used by the submitting thread only (Rasterizer::draw()).
#pragma once

#include "fragment/FragmentKey.h"
#include "fragment/FragmentProgram.h"

#include <memory>
#include <unordered_map>
#include <vector>

namespace tessera::rast {

class ProgramCache {
public:
    /// `simd` false: every key gets the generic program (RasterizerOptions).
    explicit ProgramCache(bool simd) : mSimd(simd) {}

    const FragmentProgram& get(const FragmentKey& key);
    std::size_t size() const noexcept { return mById.size(); }
    const FragmentProgram& byId(int id) const noexcept { return *mById[static_cast<std::size_t>(id)]; }

private:
    bool mSimd;
    std::vector<const FragmentProgram*> mById;
    std::unordered_map<FragmentKey, std::unique_ptr<FragmentProgram>, FragmentKeyHash> mPrograms;
};

} // namespace tessera::rast
