// Object3D: the base of every M3G object. Holds the user ID and a name (glTF
// names are kept), and lets find() search the object graph by user ID.
// Objects are shared with std::shared_ptr (M3G objects may be referenced from
// several places); parents are not owned by their children.
#pragma once

#include <engine/Error.h>

#include <memory>
#include <string>
#include <vector>

namespace tessera {

template <class T> using Ref = std::shared_ptr<T>;

class Object3D : public std::enable_shared_from_this<Object3D> {
public:
    virtual ~Object3D() = default;

    int getUserID() const noexcept { return userID_; }
    void setUserID(int id) noexcept { userID_ = id; }
    const std::string& getName() const noexcept { return name_; }
    void setName(std::string name) { name_ = std::move(name); }

    /// Objects directly referenced by this one (children, components, images…).
    virtual std::vector<Object3D*> getReferences() const { return {}; }
    /// This object or the first referenced one, depth first, whose user ID is `userID`.
    Object3D* find(int userID);

    /// Revision counter: bumped by every setter, so caches can tell when to rebuild.
    unsigned revision() const noexcept { return revision_; }

protected:
    Object3D() = default;
    Object3D(const Object3D&) = default;
    Object3D& operator=(const Object3D&) = default;
    void touch() noexcept { ++revision_; }

private:
    int userID_ = 0;
    std::string name_;
    unsigned revision_ = 1;
};

} // namespace tessera
