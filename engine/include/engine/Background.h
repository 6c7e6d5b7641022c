// Background: how the colour and depth buffers are cleared before a World is
// rendered (M3G 1.1). Default colour (0, 0, 0, 0), both clears enabled.
#pragma once

#include <engine/Image2D.h>
#include <engine/Object3D.h>

#include <glm/vec4.hpp>

namespace tessera {

class Background : public Object3D {
public:
    enum ImageMode { BORDER = 32, REPEAT = 33 };

    void setColor(const glm::vec4& rgba) { color_ = rgba; touch(); }
    const glm::vec4& getColor() const noexcept { return color_; }
    void setColorClearEnable(bool on) { colorClear_ = on; touch(); }
    bool isColorClearEnabled() const noexcept { return colorClear_; }
    void setDepthClearEnable(bool on) { depthClear_ = on; touch(); }
    bool isDepthClearEnabled() const noexcept { return depthClear_; }
    void setImage(Ref<Image2D> image) { image_ = std::move(image); touch(); }
    const Ref<Image2D>& getImage() const noexcept { return image_; }

    std::vector<Object3D*> getReferences() const override;

private:
    glm::vec4 color_{0.0f};
    bool colorClear_ = true, depthClear_ = true;
    Ref<Image2D> image_;
};

} // namespace tessera
