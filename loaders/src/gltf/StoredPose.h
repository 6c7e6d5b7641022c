// StoredPose: the imported value of every property an AnimationTrack of the
// world targets, captured once after the build, so ImportResult::apply() can put
// them back before posing: apply(i, t) is then the same whatever was applied
// before (M3G's animate() leaves a property no active track drives as it was,
// which would keep the previous animation's pose). The objects are held weakly:
// one the application removed from the world is skipped. Properties the loader
// never animates (Texture, Background, Fog, VertexBuffer colours, CROP, …) are not
// captured. Private to the loaders.
#pragma once

#include <loaders/GltfImporter.h>

#include <functional>
#include <memory>
#include <vector>

namespace tessera::loaders {

struct StoredPose {
    std::vector<std::function<void()>> restorers; ///< one per (object, animated property)

    /// The current values of the animated properties of everything reachable from
    /// `root` through getReferences() (each object once).
    static std::shared_ptr<StoredPose> capture(Object3D& root);
    /// Sets each captured property back to its captured value.
    void restore() const;
};

} // namespace tessera::loaders
