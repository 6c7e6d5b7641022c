// GeometryCache: see GeometryCache.h.
#include "render/GeometryCache.h"

#include <algorithm>
#include <atomic>
#include <limits>

namespace tessera::render {

std::uint64_t nextStreamsVersion() noexcept {
    static std::atomic<std::uint64_t> counter{0};
    return ++counter;
}

namespace {

std::vector<unsigned> revisionsOf(const VertexBuffer& b) {
    std::vector<unsigned> r{b.revision()};
    for (Object3D* o : b.getReferences()) r.push_back(o->revision());
    return r;
}

std::vector<float> scaled(const VertexArray& a, float scale, const glm::vec3& bias) {
    std::vector<float> v = a.toFloats();
    const int n = a.getComponentCount();
    for (std::size_t i = 0; i < v.size(); ++i) {
        const int c = static_cast<int>(i % static_cast<std::size_t>(n));
        v[i] = v[i] * scale + (c < 3 ? bias[c] : 0.0f);
    }
    return v;
}

VertexStreams build(const VertexBuffer& b) {
    VertexStreams s;
    s.vertexCount = b.getVertexCount();
    if (const auto& p = b.getPositions()) {
        s.positionComponents = p->getComponentCount();
        s.positions = scaled(*p, b.getPositionScale(), b.getPositionBias());
        glm::vec3 lo(std::numeric_limits<float>::max()), hi(std::numeric_limits<float>::lowest());
        for (int v = 0; v < s.vertexCount; ++v) {
            for (int c = 0; c < 3; ++c) {
                const float x = c < s.positionComponents
                                    ? s.positions[static_cast<std::size_t>(v * s.positionComponents + c)]
                                    : 0.0f;
                lo[c] = std::min(lo[c], x);
                hi[c] = std::max(hi[c], x);
            }
        }
        if (s.vertexCount > 0) { s.boundsMin = lo; s.boundsMax = hi; }
    }
    if (const auto& n = b.getNormals()) s.normals = n->toFloats();
    if (const auto& t = b.getTangents()) s.tangents = t->toFloats();
    if (const auto& c = b.getColors()) {
        s.colorComponents = c->getComponentCount();
        s.colors = c->toFloats();
    }
    for (int u = 0; u < VertexBuffer::MAX_TEXTURE_UNITS; ++u) {
        if (const auto& t = b.getTexCoords(u)) {
            s.texCoordComponents[static_cast<std::size_t>(u)] = t->getComponentCount();
            s.texCoords[static_cast<std::size_t>(u)] = scaled(*t, b.getTexCoordScale(u), b.getTexCoordBias(u));
        }
    }
    return s;
}

// Image2D → RGBA8 texels, with the base format the texture environment sees
// (GLES 1.1 table 3.15): luminance replicated into R, G, B.
/// The image's texels as RGBA8 (luminance replicated into R, G, B) and the base
/// format the texture environment sees.
std::vector<std::uint8_t> toRgba8(const Image2D& image, rast::TextureFormat& format) {
    const std::size_t n = static_cast<std::size_t>(image.getWidth()) * image.getHeight();
    const auto& px = image.pixels();
    std::vector<std::uint8_t> rgba(n * 4);
    for (std::size_t i = 0; i < n; ++i) {
        std::uint8_t* d = &rgba[i * 4];
        switch (image.getFormat()) {
        case Image2D::ALPHA: d[0] = d[1] = d[2] = 0; d[3] = px[i]; break;
        case Image2D::LUMINANCE: d[0] = d[1] = d[2] = px[i]; d[3] = 255; break;
        case Image2D::LUMINANCE_ALPHA: d[0] = d[1] = d[2] = px[i * 2]; d[3] = px[i * 2 + 1]; break;
        case Image2D::RGB: d[0] = px[i * 3]; d[1] = px[i * 3 + 1]; d[2] = px[i * 3 + 2]; d[3] = 255; break;
        case Image2D::RGBA: std::copy_n(&px[i * 4], 4, d); break;
        }
    }
    switch (image.getFormat()) {
    case Image2D::ALPHA: format = rast::TextureFormat::Alpha; break;
    case Image2D::LUMINANCE: format = rast::TextureFormat::Luminance; break;
    case Image2D::LUMINANCE_ALPHA: format = rast::TextureFormat::LuminanceAlpha; break;
    case Image2D::RGB: format = rast::TextureFormat::RGB; break;
    case Image2D::RGBA: format = rast::TextureFormat::RGBA; break;
    }
    return rgba;
}

std::shared_ptr<const rast::Texture> makeTexture(const Image2D& image, bool mipmaps) {
    rast::TextureFormat format = rast::TextureFormat::RGBA;
    std::vector<std::uint8_t> rgba = toRgba8(image, format);
    return rast::Texture::create(image.getWidth(), image.getHeight(), format, std::move(rgba), mipmaps);
}

std::vector<unsigned> cubeRevisions(const TextureCube& cube) {
    std::vector<unsigned> r{cube.revision()};
    for (int f = 0; f < 6; ++f) r.push_back(cube.getFace(static_cast<TextureCube::Face>(f))->revision());
    return r;
}

} // namespace

const VertexStreams& GeometryCache::streams(const VertexBuffer& buffer) {
    StreamEntry& e = streams_[&buffer];
    const auto revisions = revisionsOf(buffer);
    const auto self = buffer.weak_from_this();
    if (e.owner.owner_before(self) || self.owner_before(e.owner) || e.owner.expired() || e.revisions != revisions) {
        e.owner = self;
        e.revisions = revisions;
        e.streams = build(buffer);
        e.streams.version = nextStreamsVersion();
    }
    return e.streams;
}

std::shared_ptr<const rast::Texture> GeometryCache::texture(const Image2D& image, bool mipmaps) {
    TextureEntry& e = textures_[mipmaps ? 1 : 0][&image];
    const auto self = image.weak_from_this();
    if (!e.texture || e.owner.owner_before(self) || self.owner_before(e.owner) || e.owner.expired() ||
        e.revision != image.revision()) {
        e.owner = self;
        e.revision = image.revision();
        e.texture = makeTexture(image, mipmaps);
    }
    return e.texture;
}

std::shared_ptr<const rast::Texture> GeometryCache::cubeTexture(const TextureCube& cube, bool mipmaps) {
    CubeEntry& e = cubes_[mipmaps ? 1 : 0][&cube];
    const auto self = cube.weak_from_this();
    std::vector<unsigned> revisions = cubeRevisions(cube);
    if (!e.texture || e.owner.owner_before(self) || self.owner_before(e.owner) || e.owner.expired() ||
        e.revisions != revisions) {
        std::array<std::vector<std::uint8_t>, 6> faces;
        rast::TextureFormat format = rast::TextureFormat::RGBA;
        for (int f = 0; f < 6; ++f)
            faces[static_cast<std::size_t>(f)] = toRgba8(*cube.getFace(static_cast<TextureCube::Face>(f)), format);
        e.owner = self;
        e.revisions = std::move(revisions);
        e.texture = rast::Texture::createCube(cube.getSize(), format, std::move(faces), mipmaps);
    }
    return e.texture;
}

void GeometryCache::collectGarbage() {
    std::erase_if(streams_, [](const auto& kv) { return kv.second.owner.expired(); });
    for (auto& map : textures_) std::erase_if(map, [](const auto& kv) { return kv.second.owner.expired(); });
    for (auto& map : cubes_) std::erase_if(map, [](const auto& kv) { return kv.second.owner.expired(); });
}

} // namespace tessera::render
