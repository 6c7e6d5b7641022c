// VertexBuffer: the vertex arrays of a Mesh (M3G 1.1). Positions and texture
// coordinates carry M3G's scale and bias (value · scale + bias); normals and
// colours are used as their (normalized) values. Without a colour array every
// vertex has the default colour (white). Tangents (glTF TANGENT) are only read
// by dot3 bump lighting (Texture::setBumpLight).
#pragma once

#include <engine/VertexArray.h>

#include <rasterizer/Limits.h>

#include <array>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace tessera {

class VertexBuffer : public Object3D {
public:
    static constexpr int MAX_TEXTURE_UNITS = rast::MAX_TEXTURE_UNITS;

    /// Expects 2–4 components (M3G: 3); all arrays of a buffer have one vertex count.
    void setPositions(Ref<VertexArray> positions, float scale = 1.0f, const glm::vec3& bias = glm::vec3(0.0f));
    void setNormals(Ref<VertexArray> normals);       ///< expects 3 components
    void setColors(Ref<VertexArray> colors);         ///< expects 3 or 4 components
    void setTexCoords(int unit, Ref<VertexArray> texCoords, float scale = 1.0f,
                      const glm::vec3& bias = glm::vec3(0.0f)); ///< 1–4 components
    void setDefaultColor(const glm::vec4& rgba) { defaultColor_ = rgba; touch(); }
    /// Expects 4 components: xyz the tangent, w = ±1 the handedness of the bitangent
    /// B = w·(N × T) (glTF TANGENT). Null removes them.
    void setTangents(Ref<VertexArray> tangents);

    const Ref<VertexArray>& getPositions() const noexcept { return positions_; }
    float getPositionScale() const noexcept { return positionScale_; }
    const glm::vec3& getPositionBias() const noexcept { return positionBias_; }
    const Ref<VertexArray>& getNormals() const noexcept { return normals_; }
    const Ref<VertexArray>& getColors() const noexcept { return colors_; }
    const Ref<VertexArray>& getTangents() const noexcept { return tangents_; }
    const Ref<VertexArray>& getTexCoords(int unit) const;
    float getTexCoordScale(int unit) const;
    const glm::vec3& getTexCoordBias(int unit) const;
    const glm::vec4& getDefaultColor() const noexcept { return defaultColor_; }

    /// Vertex count of the arrays (0 when empty).
    int getVertexCount() const noexcept;

    std::vector<Object3D*> getReferences() const override;

    /// A copy sharing the vertex arrays, with the same scales and biases.
    Ref<Object3D> duplicate() const override;

private:
    void checkCount(const VertexArray& a, const char* call) const;
    Ref<VertexArray> positions_, normals_, colors_, tangents_;
    float positionScale_ = 1.0f;
    glm::vec3 positionBias_{0.0f};
    std::array<Ref<VertexArray>, MAX_TEXTURE_UNITS> texCoords_{};
    std::array<float, MAX_TEXTURE_UNITS> texScale_{1, 1, 1, 1};
    std::array<glm::vec3, MAX_TEXTURE_UNITS> texBias_{};
    glm::vec4 defaultColor_{1.0f};
};

} // namespace tessera
