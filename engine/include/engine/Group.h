// Group: a Node with ordered children. A node has at most one parent; adding a
// node that already has one, the group itself, or one of its ancestors is an error.
#pragma once

#include <engine/Node.h>

#include <vector>

namespace tessera {

class Group : public Node {
public:
    Group() = default;
    ~Group() override; ///< detaches the children, which may outlive the group
    Group(const Group&) = delete;
    Group& operator=(const Group&) = delete;

    void addChild(Ref<Node> child);
    void removeChild(const Node* child);
    int getChildCount() const noexcept { return static_cast<int>(children_.size()); }
    Node* getChild(int index) const;
    const std::vector<Ref<Node>>& children() const noexcept { return children_; }

    std::vector<Object3D*> getReferences() const override;

private:
    std::vector<Ref<Node>> children_;
};

} // namespace tessera
