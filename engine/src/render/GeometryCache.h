// GeometryCache: the float vertex streams and rasterizer textures the frame
// compiler hands to the rasterizer, converted once from the engine's typed
// VertexArrays and Image2Ds and rebuilt only when a source's revision changes.
// Entries hold weak references, so a destroyed object never aliases a new one
// that happens to reuse its address. Called by Graphics3D once per draw.
#pragma once

#include <engine/Image2D.h>
#include <engine/TextureCube.h>
#include <engine/VertexBuffer.h>

#include <rasterizer/Texture.h>

#include <array>
#include <cstdint>
#include <glm/vec3.hpp>
#include <memory>
#include <unordered_map>
#include <vector>

namespace tessera::render {

/// Float copies of a VertexBuffer's arrays, scale and bias applied.
struct VertexStreams {
    int vertexCount = 0;
    std::vector<float> positions;   ///< positionComponents per vertex
    int positionComponents = 0;
    std::vector<float> normals;     ///< 3 per vertex, empty when absent
    std::vector<float> colors;      ///< colorComponents per vertex, empty when absent
    int colorComponents = 0;
    /// 4 per vertex (xyz, handedness), empty when absent; only bump lighting reads
    /// them, and deformation leaves them as they are (BumpColors.h).
    std::vector<float> tangents;
    std::array<std::vector<float>, VertexBuffer::MAX_TEXTURE_UNITS> texCoords{};
    std::array<int, VertexBuffer::MAX_TEXTURE_UNITS> texCoordComponents{};
    glm::vec3 boundsMin{0.0f}, boundsMax{0.0f}; ///< object-space box of the positions
    /// Unique per computed content, process-wide (nextStreamsVersion): caches of values
    /// derived from the streams (BumpColors) compare it instead of the data.
    std::uint64_t version = 0;
};

/// A new, never used VertexStreams::version (thread-safe).
std::uint64_t nextStreamsVersion() noexcept;

class GeometryCache {
public:
    const VertexStreams& streams(const VertexBuffer& buffer);
    /// The rasterizer texture for `image`; `mipmaps` asks for a complete chain.
    std::shared_ptr<const rast::Texture> texture(const Image2D& image, bool mipmaps);
    /// The rasterizer cube map of `cube`'s six faces (rebuilt when it or a face changes).
    std::shared_ptr<const rast::Texture> cubeTexture(const TextureCube& cube, bool mipmaps);
    /// Forgets entries whose objects are gone (called once per frame).
    void collectGarbage();

private:
    struct StreamEntry {
        std::weak_ptr<const Object3D> owner;
        std::vector<unsigned> revisions;
        VertexStreams streams;
    };
    struct TextureEntry {
        std::weak_ptr<const Object3D> owner;
        unsigned revision = 0;
        std::shared_ptr<const rast::Texture> texture;
    };
    std::unordered_map<const VertexBuffer*, StreamEntry> streams_;
    std::unordered_map<const Image2D*, TextureEntry> textures_[2]; // [mipmaps]
    struct CubeEntry {
        std::weak_ptr<const Object3D> owner;
        std::vector<unsigned> revisions; // the cube's, then each face's
        std::shared_ptr<const rast::Texture> texture;
    };
    std::unordered_map<const TextureCube*, CubeEntry> cubes_[2]; // [mipmaps]
};

} // namespace tessera::render
