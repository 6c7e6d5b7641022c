// The fragment program cache (see ProgramCache.h).
#include "fragment/ProgramCache.h"

#include "fragment/programs/FastSpec.h"
#include "fragment/programs/Generic.h"

#include <span>

namespace tessera::rast {

namespace {

const FastProgram* findFast(const FragmentKey& key) noexcept {
    for (std::span<const FastProgram> table : {std::span(FAST_PROGRAMS_UNTEXTURED), std::span(FAST_PROGRAMS_TEXTURED)})
        for (const FastProgram& p : table)
            if (p.matches(key)) return &p;
    return nullptr;
}

} // namespace

const FragmentProgram& ProgramCache::get(const FragmentKey& key) {
    auto [it, inserted] = mPrograms.try_emplace(key);
    if (inserted) {
        auto program = std::make_unique<FragmentProgram>();
        program->key = key;
        program->rasterize = &rasterizeGeneric;
        program->id = static_cast<int>(mById.size());
        if (const FastProgram* fast = mFast ? findFast(key) : nullptr) {
            program->rasterize = fast->rasterize;
            program->instance = fast->name;
        }
        mById.push_back(program.get());
        it->second = std::move(program);
    }
    return *it->second;
}

} // namespace tessera::rast
