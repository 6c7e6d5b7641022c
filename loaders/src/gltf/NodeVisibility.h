// KHR_node_visibility: a node's `visible: false` hides the node and everything
// below it — meshes and lights — while cameras and picking are unaffected
// (the extension's README). That is exactly a Tessera Node with rendering
// disabled: RenderQueue skips its subtree and LightCollector switches off the
// lights below it; cameras are placed by transform, not by rendering.
#pragma once

#include "GltfContext.h"

#include <engine/Node.h>

namespace tessera::loaders::gltf {

/// Validate phase: each node's KHR_node_visibility is an object whose only
/// fields are `visible` (a boolean) and `extras`; ImportError Malformed otherwise.
void validateNodeVisibility(Context& ctx);

/// Build phase: disables rendering of `group` (glTF node `node`) when the file
/// says `visible: false`; leaves it alone otherwise.
void applyNodeVisibility(const Context& ctx, int node, Node& group);

} // namespace tessera::loaders::gltf
