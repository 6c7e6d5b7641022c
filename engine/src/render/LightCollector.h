// LightCollector: the lights of a World that are on this frame — in traversal
// order, below no disabled node (GLTF-MAPPING.md §3.9), at most MAX_LIGHTS — and
// their parameters in the camera's eye space, as glLight would store them.
// Called by Graphics3D::render once per frame.
#pragma once

#include <engine/Light.h>
#include <engine/World.h>

#include <rasterizer/Uniforms.h>

#include <glm/mat4x4.hpp>
#include <vector>

namespace tessera::render {

struct CollectedLight {
    const Light* light = nullptr;
    int scope = -1;
    rast::LightParams params; ///< eye space
};

/// `view` maps world to eye space.
std::vector<CollectedLight> collectLights(const World& world, const glm::mat4& view);

} // namespace tessera::render
