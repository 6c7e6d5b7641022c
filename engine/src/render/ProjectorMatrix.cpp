// ProjectorMatrix: see ProjectorMatrix.h.
#include "render/ProjectorMatrix.h"

#include <cmath>
#include <glm/matrix.hpp>

namespace tessera::render {

std::optional<glm::mat4> projectorMatrix(const Camera& projector, const glm::mat4& objectToWorld) {
    const glm::mat4 toWorld = projector.getWorldTransform();
    const float det = glm::determinant(toWorld);
    if (!(std::isfinite(det) && det != 0.0f)) return std::nullopt;
    // B = translate(½, ½, ½)·scale(½, ½, ½), column-major.
    glm::mat4 bias(0.5f);
    bias[3] = glm::vec4(0.5f, 0.5f, 0.5f, 1.0f);
    return bias * projector.getProjection(1.0f) * glm::inverse(toWorld) * objectToWorld;
}

} // namespace tessera::render
