// Node: parent link, alpha factor, enables, scope and transforms between nodes.
#include <engine/Node.h>

#include "detail/Check.h"

#include <glm/gtc/matrix_inverse.hpp>

namespace tessera {

void Node::setAlphaFactor(float a) {
    detail::checkRange(a, 0.0f, 1.0f, "Node::setAlphaFactor()", "alpha factor");
    alphaFactor_ = a;
    touch();
}

glm::mat4 Node::getWorldTransform() const {
    glm::mat4 m = getCompositeTransform();
    for (const Node* p = parent_; p; p = p->parent_) m = p->getCompositeTransform() * m;
    return m;
}

const Node& Node::getRoot() const noexcept {
    const Node* n = this;
    while (n->parent_) n = n->parent_;
    return *n;
}

bool Node::getTransformTo(const Node& target, glm::mat4& out) const {
    if (&getRoot() != &target.getRoot()) return false;
    const glm::mat4 targetWorld = target.getWorldTransform();
    if (glm::determinant(targetWorld) == 0.0f)
        raiseError(ErrorCode::Arithmetic, "Node::getTransformTo(): the target's transform is singular");
    out = glm::inverse(targetWorld) * getWorldTransform();
    return true;
}

} // namespace tessera
