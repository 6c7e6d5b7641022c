// ProjectorMatrix: the texture matrix of a unit with a projector camera
// (Texture::setProjector; GLTF-MAPPING.md §2 `projector`, §3.5): the book's
// eq. 3.8, T = B·P·M_we·M_ow, recomputed per draw because M_ow is the drawn
// mesh's. Called by Graphics3D's prepare() only for units that have a projector.
#pragma once

#include <engine/Camera.h>

#include <glm/mat4x4.hpp>
#include <optional>

namespace tessera::render {

/// B·P·M_we·M_ow for `projector` and the mesh's object-to-world `objectToWorld`:
/// P = projector.getProjection(1) (its own aspect ratio, or 1 when it has none),
/// M_we the inverse of its world transform, B the bias [−1, 1] → [0, 1] on s, t
/// and r (q untouched). Empty when the projector's world transform is singular
/// or not finite.
std::optional<glm::mat4> projectorMatrix(const Camera& projector, const glm::mat4& objectToWorld);

} // namespace tessera::render
