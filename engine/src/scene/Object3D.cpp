// Object3D::find: depth-first search of the reference graph by user ID.
#include <engine/Object3D.h>

#include <unordered_set>

namespace tessera {
namespace {
Object3D* findIn(Object3D* o, int id, std::unordered_set<Object3D*>& seen) {
    if (!o || !seen.insert(o).second) return nullptr; // shared objects are visited once
    if (o->getUserID() == id) return o;
    for (Object3D* r : o->getReferences())
        if (Object3D* hit = findIn(r, id, seen)) return hit;
    return nullptr;
}
} // namespace

Object3D* Object3D::find(int userID) {
    std::unordered_set<Object3D*> seen;
    return findIn(this, userID, seen);
}

} // namespace tessera
