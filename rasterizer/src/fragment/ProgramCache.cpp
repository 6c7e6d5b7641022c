// The fragment program cache (see ProgramCache.h).
#include "fragment/ProgramCache.h"

#include "fragment/programs/Generic.h"
#include "fragment/simd/Chain.h"

namespace tessera::rast {

const FragmentProgram& ProgramCache::get(const FragmentKey& key) {
    auto [it, inserted] = mPrograms.try_emplace(key);
    if (inserted) {
        auto program = std::make_unique<FragmentProgram>();
        program->key = key;
        program->rasterize = &rasterizeGeneric;
        program->id = static_cast<int>(mById.size());
        if (mSimd) buildChain(*program); // else, or where no chain serves the key: generic
        mById.push_back(program.get());
        it->second = std::move(program);
    }
    return *it->second;
}

} // namespace tessera::rast
