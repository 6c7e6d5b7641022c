// World: the scene root, its active camera, background and default fog.
#include <engine/World.h>

namespace tessera {

std::vector<Object3D*> World::getReferences() const {
    std::vector<Object3D*> r = Group::getReferences();
    if (background_) r.push_back(background_.get());
    if (fog_) r.push_back(fog_.get());
    return r;
}

} // namespace tessera
