// TextureCube: six square Image2Ds of one size and format on a texture unit
// (M3G 2.0's TextureCube; OES_texture_cube_map), sampled by the direction
// (s, t, r) — typically generated as REFLECTION_MAP or NORMAL_MAP, in eye space
// (GLTF-MAPPING.md §3.6: a world-aligned cube needs the texture matrix to rotate
// the vectors back). Wraps are ignored: faces clamp to their edges.
// A cube may instead be rendered by the engine (setRenderSource; GLTF-MAPPING.md
// root `cubeMaps` `render`; docs/texturing.md): Graphics3D::render(World) draws its
// six faces from a viewpoint before the main pass, whenever what it sees changed.
#pragma once

#include <engine/Image2D.h>
#include <engine/Node.h>
#include <engine/Texture.h>

#include <array>

namespace tessera {

class TextureCube : public Texture {
public:
    enum Face { POSITIVE_X = 0, NEGATIVE_X, POSITIVE_Y, NEGATIVE_Y, POSITIVE_Z, NEGATIVE_Z };

    /// Faces in the order +X, −X, +Y, −Y, +Z, −Z. Expects six non-null square
    /// images of one size and one format.
    explicit TextureCube(std::array<Ref<Image2D>, 6> faces);

    void setFaces(std::array<Ref<Image2D>, 6> faces);
    const Ref<Image2D>& getFace(Face face) const;
    int getSize() const noexcept { return faces_[0]->getWidth(); }

    /// A cube map the engine renders itself: Graphics3D::render(World) draws six 90°
    /// views (aspect 1, GL's cube-face orientations: +X, −X, +Z, −Z look with −Y up,
    /// +Y with +Z up, −Y with −Z up, face rows stored so that texel (s, t) is GL's) from
    /// `viewpoint`'s world position (its orientation is ignored) into size×size faces,
    /// between the distances `near` and `far`, before its main pass — only for cubes
    /// that appearances drawn in that pass sample, and only when something in the world
    /// changed since the cube was last rendered (a revision of any object reachable
    /// from the world other than the rendering camera, or the viewpoint's position).
    /// Meshes whose appearance samples this cube are not drawn into it (a reflector
    /// would otherwise see its inside). The faces become six new black RGB images of
    /// size×size (replacing those given to the constructor), which the engine then
    /// overwrites. Expects a non-null viewpoint (NullPointer), 1 ≤ size ≤
    /// MAX_TEXTURE_SIZE and 0 < near < far (IllegalArgument). The viewpoint is not
    /// owned: it must outlive its use (a node of the world rendered).
    void setRenderSource(Node* viewpoint, int size, float near, float far);
    /// The viewpoint of setRenderSource (null: the faces are the user's images).
    Node* getRenderViewpoint() const noexcept { return viewpoint_; }
    float getRenderNear() const noexcept { return near_; }
    float getRenderFar() const noexcept { return far_; }

    /// The combiner (Texture's), the six faces, then the render viewpoint when set.
    std::vector<Object3D*> getReferences() const override;

    /// A copy sharing the six faces and the combiner (Object3D::duplicate()); a
    /// rendered cube's copy keeps the viewpoint but gets six faces of its own, since
    /// the engine writes them.
    Ref<Object3D> duplicate() const override;

private:
    std::array<Ref<Image2D>, 6> faces_;
    Node* viewpoint_ = nullptr; // non-owning, like M3G references
    float near_ = 0.0f, far_ = 0.0f;
};

} // namespace tessera
