// Background: clear colour, enables and an optional image.
#include <engine/Background.h>

namespace tessera {

std::vector<Object3D*> Background::getReferences() const {
    if (image_) return {image_.get()};
    return {};
}

} // namespace tessera
