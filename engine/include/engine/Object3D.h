// Object3D: the base of every M3G object. Holds the user ID, a name (glTF
// names are kept) and a user object (M3G's Object3D.setUserObject; the glTF
// loader keeps each object's `extras` there), and lets find() search the object
// graph by user ID.
// Objects are shared with std::shared_ptr (M3G objects may be referenced from
// several places); parents are not owned by their children.
//
// Every object also holds its AnimationTracks (M3G 1.1 §Object3D), kept sorted
// by target property so the tracks of one property are blended together, and
// animate() applies them to this object and everything it references.
#pragma once

#include <engine/Error.h>

#include <any>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

namespace tessera {

template <class T> using Ref = std::shared_ptr<T>;

class AnimationTrack;

class Object3D : public std::enable_shared_from_this<Object3D> {
public:
    virtual ~Object3D() = default;

    int getUserID() const noexcept { return userID_; }
    void setUserID(int id) noexcept { userID_ = id; }
    const std::string& getName() const noexcept { return name_; }
    void setName(std::string name) { name_ = std::move(name); }
    /// M3G 1.1 Object3D.setUserObject(): any value the application wants to keep
    /// with this object (an empty std::any clears it). The engine never reads it;
    /// duplicate() copies it (std::any copies its value: share big data through a
    /// shared_ptr inside). Not a setter that changes rendering: revision() stays.
    void setUserObject(std::any object) noexcept { userObject_ = std::move(object); }
    /// The value given to setUserObject(), or an empty std::any. Read it with
    /// std::any_cast<T>(&getUserObject()) (nullptr when it holds no T).
    const std::any& getUserObject() const noexcept { return userObject_; }

    /// Objects directly referenced by this one (children, components, images…).
    /// The base returns the animation tracks; overrides should start from it.
    virtual std::vector<Object3D*> getReferences() const;
    /// This object or the first referenced one (animation tracks included), depth
    /// first, whose user ID is `userID`.
    Object3D* find(int userID);

    /// Adds `track` so that animate() applies it to this object. Expects a non-null
    /// track (NullPointer) whose property this object's class has, that is not
    /// already added, and whose component count matches the other tracks of the
    /// same property (IllegalArgument).
    void addAnimationTrack(Ref<AnimationTrack> track);
    /// Removes `track`; nothing happens when it is not one of this object's tracks.
    void removeAnimationTrack(const AnimationTrack* track);
    /// Track `index`, in property order. Expects index in [0, count) (IndexOutOfBounds).
    const Ref<AnimationTrack>& getAnimationTrack(int index) const;
    int getAnimationTrackCount() const noexcept { return static_cast<int>(tracks_.size()); }

    /// Animates this object and every object reachable from it through
    /// getReferences() (each once, even when shared) to world time `worldTime`:
    /// for each property, the tracks whose controller is active there and whose
    /// weight is > 0 contribute weight · value, summed (not normalised, as in M3G
    /// 1.1; ORIENTATION is then renormalised); a property with no such track is
    /// left as it was. Returns the world time for which the result stays valid
    /// (0x7FFFFFFF: until something is changed). Throws IllegalState, before
    /// changing anything, when a sequence that would be sampled is invalid
    /// (KeyframeSequence::sample).
    int animate(int worldTime);

    /// Revision counter: bumped by every setter, so caches can tell when to rebuild.
    unsigned revision() const noexcept { return revision_; }

    /// M3G 1.1 Object3D.duplicate(): a new object identical to this one except that it
    /// has no parent. The copy is shallow — the objects this one references (components,
    /// buffers, images, arrays, sequences, controllers, animation tracks) are shared,
    /// not copied — except that a Group's descendants and a SkinnedMesh's skeleton are
    /// duplicated too, each the same way. References from the duplicated node to nodes
    /// of that duplicated subtree (World's active camera, SkinnedMesh bones and joints,
    /// Node alignment references)
    /// then point to their duplicates; references leaving it still point to the
    /// originals (Nokia's core, m3g_world.c / m3g_skinnedmesh.c UpdateDuplicateReferences).
    /// User ID, name, user object, every property and the animation tracks are kept; the revision
    /// counter is copied. Every concrete class of the engine overrides it, returning an
    /// object of its own class (which tessera::duplicate() below exposes); it throws
    /// nothing but std::bad_alloc. The base, reached only by a class derived outside
    /// the engine that does not override it, throws IllegalState.
    virtual Ref<Object3D> duplicate() const;

protected:
    Object3D() = default;
    Object3D(const Object3D&) = default;
    Object3D& operator=(const Object3D&) = default;
    void touch() noexcept { ++revision_; }

private:
    int userID_ = 0;
    std::string name_;
    std::any userObject_;
    unsigned revision_ = 1;
    std::vector<Ref<AnimationTrack>> tracks_; // sorted by target property
};

/// `object.duplicate()` as its own type: `Ref<Camera> copy = duplicate(*camera);`.
/// Every concrete class returns an object of its own class, so the cast is exact.
template <class T> Ref<T> duplicate(const T& object) {
    static_assert(std::is_base_of_v<Object3D, T>, "duplicate() copies Object3Ds");
    return std::static_pointer_cast<T>(object.duplicate());
}

} // namespace tessera
