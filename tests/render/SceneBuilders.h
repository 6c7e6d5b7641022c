// Small scenes built in code for the render tests: a camera looking down −z and
// flat squares facing it (public engine API only).
#pragma once

#include <engine/Graphics3D.h>
#include <engine/Mesh.h>

#include <memory>
#include <span>
#include <vector>

namespace tessera::test {

/// A 2×2 square centred on (x, 0, −z) facing the camera, normal +z, vertex colour `rgb`.
inline Ref<Mesh> square(float z, glm::vec3 rgb, float x = 0.0f) {
    const std::vector<float> pos = {x - 1, -1, -z, x + 1, -1, -z, x + 1, 1, -z, x - 1, 1, -z};
    const std::vector<float> nrm = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};
    auto positions = std::make_shared<VertexArray>(4, 3, VertexArray::FLOAT);
    positions->set(0, 4, std::span<const float>(pos));
    auto normals = std::make_shared<VertexArray>(4, 3, VertexArray::FLOAT);
    normals->set(0, 4, std::span<const float>(nrm));
    auto vb = std::make_shared<VertexBuffer>();
    vb->setPositions(positions, 1.0f);
    vb->setNormals(normals);
    vb->setDefaultColor({rgb, 1.0f});
    auto app = std::make_shared<Appearance>();
    return std::make_shared<Mesh>(vb, std::vector<Ref<IndexBuffer>>{std::make_shared<IndexBuffer>(
                                          std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3})},
                                  std::vector<Ref<Appearance>>{app});
}

/// RGBA of pixel (x, y) of an RGBA or RGB image (alpha 255 for RGB).
inline std::array<int, 4> pixelAt(const Image2D& img, int x, int y) {
    const int bpp = Image2D::bytesPerPixel(img.getFormat());
    const std::uint8_t* p = img.pixels().data() + (static_cast<std::size_t>(y) * img.getWidth() + x) * bpp;
    return {p[0], p[1], p[2], bpp == 4 ? p[3] : 255};
}

} // namespace tessera::test
