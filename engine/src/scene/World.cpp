// World: the scene root, its active camera and background.
#include <engine/World.h>

namespace tessera {

std::vector<Object3D*> World::getReferences() const {
    std::vector<Object3D*> r = Group::getReferences();
    if (background_) r.push_back(background_.get());
    return r;
}

} // namespace tessera
