// Group: a Node with ordered children. A node has at most one parent; adding a
// node that already has one, the group itself, or one of its ancestors is an error.
#pragma once

#include <engine/Node.h>

#include <vector>

namespace tessera {

class Camera;
class RayIntersection;

class Group : public Node {
public:
    Group() = default;
    ~Group() override; ///< detaches the children, which may outlive the group
    /// The copy duplicate() makes (M3G 1.1: "the descendants of a Group are duplicated
    /// too"): this group's properties, and a duplicate of each child, in order, whose
    /// parent is the copy. The copy itself has no parent.
    Group(const Group& other);
    Group& operator=(const Group&) = delete;

    void addChild(Ref<Node> child);
    void removeChild(const Node* child);
    int getChildCount() const noexcept { return static_cast<int>(children_.size()); }
    Node* getChild(int index) const;
    const std::vector<Ref<Node>>& children() const noexcept { return children_; }

    std::vector<Object3D*> getReferences() const override;

    // Picking (M3G 1.1; defined in src/pick/GroupPick.cpp, rules in src/pick/Picker.h):
    // the closest Mesh triangle of this group's subtree that the ray meets, among
    // the nodes whose scope & `scope` ≠ 0 and whose path up to this group (this
    // group included) is picking enabled, honouring each submesh's culling (submeshes
    // of IndexBuffer::LINES or POINTS are never hit: they have no area). On a hit
    // returns true and fills `ri` (which may be null); on a miss returns false and
    // leaves `ri` unchanged.

    /// The ray through viewport point (x, y) — (0, 0) top-left, (1, 1) bottom-right —
    /// from the camera's near plane (t = 0) to its far plane (t = 1), from the
    /// camera's projection with `viewportAspect` standing in for an aspect ratio of
    /// 0 (Tessera's "the viewport's aspect"; M3G has no such case, hence default 1).
    /// With an infinite far plane the direction is the unit vector (in camera
    /// coordinates) towards the point. Points outside [0, 1] are allowed; NaN misses.
    /// Throws IllegalState when the camera is not in this group's tree, IllegalArgument
    /// unless viewportAspect is positive and finite, Arithmetic when the projection
    /// or this group's world transform is singular.
    bool pick(int scope, float x, float y, const Camera& camera, RayIntersection* ri,
              float viewportAspect = 1.0f) const;
    /// The ray origin + t·direction, t ≥ 0, in this group's coordinates (distances are
    /// in units of the direction's length). Throws IllegalArgument when the direction
    /// is (0, 0, 0); a NaN or infinite origin or direction misses.
    bool pick(int scope, float ox, float oy, float oz, float dx, float dy, float dz, RayIntersection* ri) const;

    /// A copy whose children are duplicates of these, in order (Object3D::duplicate()).
    Ref<Object3D> duplicate() const override;

private:
    std::vector<Ref<Node>> children_;
};

} // namespace tessera
