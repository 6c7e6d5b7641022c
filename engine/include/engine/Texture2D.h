// Texture2D: an Image2D applied to a texture unit (M3G 1.1), with the unit's
// texture-environment function, filters, wraps and — being a Transformable —
// the unit's texture matrix. Filters are GL's min/mag pair (a superset of M3G's
// level/image filter, needed by glTF samplers); setFiltering() sets them the M3G
// way. coordinateSet (a Tessera extension) picks which texture-coordinate array
// of the VertexBuffer feeds the unit (glTF's texCoord); -1 = the unit's own.
#pragma once

#include <engine/Image2D.h>
#include <engine/Transformable.h>

#include <glm/vec4.hpp>

namespace tessera {

class Texture2D : public Transformable {
public:
    enum Filter {
        FILTER_BASE_LEVEL = 208, FILTER_LINEAR = 209, FILTER_NEAREST = 210,
        // GL's minification filters (Tessera): used with setMinMagFilter
        FILTER_NEAREST_MIPMAP_NEAREST = 211, FILTER_LINEAR_MIPMAP_NEAREST = 212,
        FILTER_NEAREST_MIPMAP_LINEAR = 213, FILTER_LINEAR_MIPMAP_LINEAR = 214
    };
    enum Function { FUNC_ADD = 224, FUNC_BLEND = 225, FUNC_DECAL = 226, FUNC_MODULATE = 227, FUNC_REPLACE = 228 };
    enum Wrap { WRAP_CLAMP = 240, WRAP_REPEAT = 241, WRAP_MIRROR = 242 };

    /// Expects a non-null image.
    explicit Texture2D(Ref<Image2D> image);

    void setImage(Ref<Image2D> image);
    const Ref<Image2D>& getImage() const noexcept { return image_; }

    /// M3G's pair: level filter (BASE_LEVEL, LINEAR, NEAREST) and image filter (LINEAR, NEAREST).
    void setFiltering(Filter levelFilter, Filter imageFilter);
    /// GL's pair: any of the six min filters and NEAREST or LINEAR for magnification.
    void setMinMagFilter(Filter minFilter, Filter magFilter);
    Filter getMinFilter() const noexcept { return minFilter_; }
    Filter getMagFilter() const noexcept { return magFilter_; }

    void setWrapping(Wrap s, Wrap t);
    Wrap getWrappingS() const noexcept { return wrapS_; }
    Wrap getWrappingT() const noexcept { return wrapT_; }

    void setBlending(Function f) { function_ = f; touch(); }
    Function getBlending() const noexcept { return function_; }
    void setBlendColor(const glm::vec4& rgba) { blendColor_ = rgba; touch(); }
    const glm::vec4& getBlendColor() const noexcept { return blendColor_; }

    void setCoordinateSet(int set) { coordinateSet_ = set; touch(); }
    int getCoordinateSet() const noexcept { return coordinateSet_; }

    std::vector<Object3D*> getReferences() const override;

private:
    Ref<Image2D> image_;
    Filter minFilter_ = FILTER_LINEAR_MIPMAP_LINEAR, magFilter_ = FILTER_LINEAR;
    Wrap wrapS_ = WRAP_REPEAT, wrapT_ = WRAP_REPEAT;
    Function function_ = FUNC_MODULATE;
    glm::vec4 blendColor_{0.0f};
    int coordinateSet_ = -1;
};

} // namespace tessera
