// tessera-make-assets: writes Tessera's sample scenes (glTF 2.0 + .bin + PNG textures).
//
//   tessera-make-assets OUTPUT_DIR
//
// Everything is procedural and deterministic: the same bytes on every run.
// Scene written:
//   textured-lit.gltf / textured-lit.bin / floor-tiles.png / crate.png
//   A small still life: a tiled floor, a wooden crate, a glossy red sphere and a
//   vertex-coloured pyramid, lit by a directional "Sun" and a point "Lamp"
//   (KHR_lights_punctual), seen by one perspective "Camera".
// See assets/README.md and docs for the glTF → engine mapping (GLTF-MAPPING.md §1).

#include <nlohmann/json.hpp>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

namespace {

using Json = nlohmann::ordered_json;  // keeps insertion order: readable and deterministic

// ---------------------------------------------------------------------------------------
// Small vector maths
// ---------------------------------------------------------------------------------------
struct Vec2 {
    float x = 0, y = 0;
};
struct Vec3 {
    float x = 0, y = 0, z = 0;
};
Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
Vec3 operator*(Vec3 a, float s) { return {a.x * s, a.y * s, a.z * s}; }
float dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
Vec3 cross(Vec3 a, Vec3 b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
float length(Vec3 a) { return std::sqrt(dot(a, a)); }
Vec3 normalize(Vec3 a) { return a * (1.0f / length(a)); }

struct Quat {
    double x = 0, y = 0, z = 0, w = 1;
};

[[noreturn]] void fail(const std::string& msg) {
    std::cerr << "tessera-make-assets: " << msg << "\n";
    std::exit(1);
}

// Rotation whose local −Z axis points along `forward` and whose local +Y is as close to
// `up` as possible (the glTF convention for cameras and lights).
Quat lookRotation(Vec3 forward, Vec3 up) {
    const Vec3 back = normalize(forward * -1.0f);  // local +Z
    const Vec3 right = normalize(cross(up, back));  // local +X
    const Vec3 realUp = cross(back, right);          // local +Y
    // Rotation matrix with columns right, realUp, back → quaternion.
    const double m00 = right.x, m01 = realUp.x, m02 = back.x;
    const double m10 = right.y, m11 = realUp.y, m12 = back.y;
    const double m20 = right.z, m21 = realUp.z, m22 = back.z;
    Quat q;
    const double trace = m00 + m11 + m22;
    if (trace > 0) {
        const double s = std::sqrt(trace + 1.0) * 2.0;
        q = {(m21 - m12) / s, (m02 - m20) / s, (m10 - m01) / s, 0.25 * s};
    } else if (m00 > m11 && m00 > m22) {
        const double s = std::sqrt(1.0 + m00 - m11 - m22) * 2.0;
        q = {0.25 * s, (m01 + m10) / s, (m02 + m20) / s, (m21 - m12) / s};
    } else if (m11 > m22) {
        const double s = std::sqrt(1.0 + m11 - m00 - m22) * 2.0;
        q = {(m01 + m10) / s, 0.25 * s, (m12 + m21) / s, (m02 - m20) / s};
    } else {
        const double s = std::sqrt(1.0 + m22 - m00 - m11) * 2.0;
        q = {(m02 + m20) / s, (m12 + m21) / s, 0.25 * s, (m10 - m01) / s};
    }
    const double n = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
    if (q.w < 0) {
        return {-q.x / n, -q.y / n, -q.z / n, -q.w / n};
    }
    return {q.x / n, q.y / n, q.z / n, q.w / n};
}

// Rotates v by the unit quaternion q.
Vec3 rotate(Quat q, Vec3 v) {
    const Vec3 u{static_cast<float>(q.x), static_cast<float>(q.y), static_cast<float>(q.z)};
    const float s = static_cast<float>(q.w);
    return u * (2.0f * dot(u, v)) + v * (s * s - dot(u, u)) + cross(u, v) * (2.0f * s);
}

Quat axisAngleY(double radians) { return {0.0, std::sin(radians / 2), 0.0, std::cos(radians / 2)}; }

Json quatJson(Quat q) { return Json::array({q.x, q.y, q.z, q.w}); }
// Layout values are decimal literals held in floats: print them as the short decimal
// they came from (-0.95, not -0.949999988079071).
double shortDecimal(float f) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.7g", static_cast<double>(f));
    return std::strtod(buf, nullptr);
}
Json vec3Json(Vec3 v) { return Json::array({shortDecimal(v.x), shortDecimal(v.y), shortDecimal(v.z)}); }

// ---------------------------------------------------------------------------------------
// Procedural textures (integer hashing only: identical pixels on every platform)
// ---------------------------------------------------------------------------------------
std::uint32_t hash3(std::uint32_t x, std::uint32_t y, std::uint32_t seed) {
    std::uint32_t h = x * 0x8da6b343u ^ y * 0xd8163841u ^ seed * 0xcb1ab31fu;
    h ^= h >> 16;
    h *= 0x7feb352du;
    h ^= h >> 15;
    h *= 0x846ca68bu;
    h ^= h >> 16;
    return h;
}
// Uniform in [0, 1).
float hash01(int x, int y, std::uint32_t seed) {
    return static_cast<float>(hash3(static_cast<std::uint32_t>(x), static_cast<std::uint32_t>(y), seed) >> 8) /
           16777216.0f;
}
// 1-D value noise along x with period `period` (smoothstep interpolation), in [0, 1).
float valueNoise1(float x, int row, int period, std::uint32_t seed) {
    const float fl = std::floor(x);
    const int i = static_cast<int>(fl);
    const float t = x - fl;
    const float s = t * t * (3.0f - 2.0f * t);
    const float a = hash01(((i % period) + period) % period, row, seed);
    const float b = hash01((((i + 1) % period) + period) % period, row, seed);
    return a + (b - a) * s;
}

struct Image {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgb;  // row 0 is the top row (texture coordinate v = 0)
    void set(int x, int y, float r, float g, float b) {
        const auto q = [](float c) {
            return static_cast<std::uint8_t>(std::clamp(static_cast<int>(std::lround(c)), 0, 255));
        };
        auto* p = &rgb[(static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 3];
        p[0] = q(r);
        p[1] = q(g);
        p[2] = q(b);
    }
};

// 128×128, 4×4 tiles of 32 px in a checker of two warm greys, 1 px darker grout on every
// tile edge (2 px between tiles, also across the repeat seam), slight per-tile tone and
// per-pixel speckle. Tiles seamlessly with REPEAT.
Image makeFloorTiles() {
    constexpr int kSize = 128, kTile = 32;
    Image img{kSize, kSize, std::vector<std::uint8_t>(kSize * kSize * 3)};
    const float light[3] = {182, 170, 154};
    const float dark[3] = {132, 122, 110};
    const float grout[3] = {92, 86, 80};
    for (int y = 0; y < kSize; ++y) {
        for (int x = 0; x < kSize; ++x) {
            const int tx = x / kTile, ty = y / kTile;
            const int lx = x % kTile, ly = y % kTile;
            const bool isGrout = lx == 0 || ly == 0 || lx == kTile - 1 || ly == kTile - 1;
            const float* base = isGrout ? grout : (((tx + ty) % 2 == 0) ? light : dark);
            const float tileTone = isGrout ? 0.0f : (hash01(tx, ty, 11) - 0.5f) * 12.0f;
            const float speckle = (hash01(x, y, 12) - 0.5f) * 10.0f;
            // Soft bevel: the pixels next to the grout are a touch darker.
            const bool nearGrout = !isGrout && (lx == 1 || ly == 1 || lx == kTile - 2 || ly == kTile - 2);
            const float bevel = nearGrout ? -10.0f : 0.0f;
            const float d = tileTone + speckle + bevel;
            img.set(x, y, base[0] + d, base[1] + d, base[2] + d * 0.9f);
        }
    }
    return img;
}

// 128×128 wooden crate face: a dark frame (12 px) around four horizontal planks, a
// diagonal brace, plank gaps, wood grain and nail heads at the frame corners.
Image makeCrate() {
    constexpr int kSize = 128, kFrame = 12;
    Image img{kSize, kSize, std::vector<std::uint8_t>(kSize * kSize * 3)};
    const float plank[3] = {184, 134, 78};
    const float frame[3] = {132, 88, 46};
    const float gap[3] = {58, 36, 18};
    const int inner = kSize - 2 * kFrame;  // 104
    const int plankH = inner / 4;           // 26
    for (int y = 0; y < kSize; ++y) {
        for (int x = 0; x < kSize; ++x) {
            const bool inFrame = x < kFrame || y < kFrame || x >= kSize - kFrame || y >= kSize - kFrame;
            // Brace from bottom-left to top-right of the inner area, 14 px wide.
            const int ix = x - kFrame, iy = y - kFrame;
            const int braceDist = std::abs((ix + iy) - (inner - 1));  // distance along x+y
            const bool inBrace = !inFrame && braceDist <= 10;
            const bool braceEdge = !inFrame && (braceDist == 10 || braceDist == 11);
            const float* base = plank;
            float grainCoord = 0, tone = 0;
            int row = 0;
            if (inFrame) {
                base = frame;
                const bool vertical = (x < kFrame || x >= kSize - kFrame) && !(y < kFrame || y >= kSize - kFrame);
                grainCoord = vertical ? static_cast<float>(y) * 0.09f + static_cast<float>(x) * 0.8f
                                      : static_cast<float>(x) * 0.09f + static_cast<float>(y) * 0.8f;
                row = vertical ? 1 : 2;
            } else if (inBrace) {
                base = frame;
                // Grain along the brace (direction (1, −1)).
                grainCoord = static_cast<float>(ix - iy) * 0.064f + static_cast<float>(ix + iy) * 0.57f;
                row = 3;
                tone = 6;
            } else {
                const int p = iy / plankH;
                row = 10 + p;
                tone = (hash01(p, 0, 21) - 0.5f) * 22.0f;
                grainCoord = static_cast<float>(x) * 0.09f + static_cast<float>(iy % plankH) * 0.9f +
                             static_cast<float>(p) * 7.0f;
            }
            // Grain: stripes whose phase wanders with 1-D noise, as a triangle wave.
            const float wander = valueNoise1(grainCoord * 0.15f, row, 64, 31) * 4.0f;
            const float stripe = grainCoord * 0.6f + wander;
            const float tri = std::abs(stripe - 2.0f * std::floor(stripe * 0.5f) - 1.0f);  // 0..1
            const float grain = (tri - 0.5f) * 22.0f;
            const float speckle = (hash01(x, y, 32) - 0.5f) * 8.0f;
            float r = base[0] + grain + tone + speckle;
            float g = base[1] + grain * 0.8f + tone * 0.8f + speckle;
            float b = base[2] + grain * 0.5f + tone * 0.5f + speckle;
            const bool plankGap = !inFrame && !inBrace && (iy % plankH == 0) && iy != 0;
            const bool frameEdge = (x == kFrame - 1 || x == kSize - kFrame || y == kFrame - 1 || y == kSize - kFrame) &&
                                   x >= kFrame - 1 && x <= kSize - kFrame && y >= kFrame - 1 && y <= kSize - kFrame;
            const bool outerEdge = x == 0 || y == 0 || x == kSize - 1 || y == kSize - 1;
            if (plankGap || frameEdge || braceEdge || outerEdge) {
                r = gap[0];
                g = gap[1];
                b = gap[2];
            }
            // Nail heads: 3×3 px dark squares with a highlight, at the frame corners.
            for (const int cx : {kFrame / 2, kSize - 1 - kFrame / 2}) {
                for (const int cy : {kFrame / 2, kSize - 1 - kFrame / 2}) {
                    if (std::abs(x - cx) <= 1 && std::abs(y - cy) <= 1) {
                        const bool hi = x == cx - 1 && y == cy - 1;
                        r = hi ? 150.0f : 70.0f;
                        g = hi ? 150.0f : 68.0f;
                        b = hi ? 150.0f : 66.0f;
                    }
                }
            }
            img.set(x, y, r, g, b);
        }
    }
    return img;
}

void writePng(const std::filesystem::path& path, const Image& img) {
    auto out = OIIO::ImageOutput::create(path.string());
    if (!out) {
        fail("cannot create a PNG writer for " + path.string() + ": " + OIIO::geterror());
    }
    OIIO::ImageSpec spec(img.width, img.height, 3, OIIO::TypeDesc::UINT8);
    spec.attribute("png:compressionLevel", 9);
    if (!out->open(path.string(), spec) || !out->write_image(OIIO::TypeDesc::UINT8, img.rgb.data()) ||
        !out->close()) {
        fail("cannot write " + path.string() + ": " + out->geterror());
    }
}

// ---------------------------------------------------------------------------------------
// Meshes
// ---------------------------------------------------------------------------------------
struct MeshData {
    std::vector<Vec3> positions, normals;
    std::vector<Vec2> uvs;                           // empty: no TEXCOORD_0
    std::vector<std::array<std::uint8_t, 4>> colors;  // empty: no COLOR_0
    std::vector<std::uint16_t> indices;

    std::uint16_t vertex(Vec3 p, Vec3 n) {
        positions.push_back(p);
        normals.push_back(normalize(n));
        if (positions.size() > 65535) {
            fail("too many vertices for u16 indices");
        }
        return static_cast<std::uint16_t>(positions.size() - 1);
    }
    void tri(std::uint16_t a, std::uint16_t b, std::uint16_t c) { indices.insert(indices.end(), {a, b, c}); }
};

// size × size quad on y = 0 facing +Y, `cells` × `cells` grid, UV 0..uvRepeat.
MeshData makeFloor(float size, int cells, float uvRepeat) {
    MeshData m;
    const int n = cells + 1;
    for (int j = 0; j < n; ++j) {      // along z
        for (int i = 0; i < n; ++i) {  // along x
            const float fx = static_cast<float>(i) / static_cast<float>(cells);
            const float fz = static_cast<float>(j) / static_cast<float>(cells);
            m.vertex({(fx - 0.5f) * size, 0.0f, (fz - 0.5f) * size}, {0, 1, 0});
            m.uvs.push_back({fx * uvRepeat, fz * uvRepeat});
        }
    }
    for (int j = 0; j < cells; ++j) {
        for (int i = 0; i < cells; ++i) {
            const auto v = [n](int ii, int jj) { return static_cast<std::uint16_t>(jj * n + ii); };
            // (i, j) → (i, j+1) → (i+1, j): (+Z) × (+X) = +Y, counter-clockwise from above.
            m.tri(v(i, j), v(i, j + 1), v(i + 1, j));
            m.tri(v(i + 1, j), v(i, j + 1), v(i + 1, j + 1));
        }
    }
    return m;
}

// Axis-aligned cube of half-size h centred on the origin, 24 vertices, per-face normals.
// On the four sides the image's top row (v = 0) is at the top (+Y).
MeshData makeCube(float h) {
    MeshData m;
    struct Face {
        Vec3 n, u, v;  // u × v = n; v points to the image's top
    };
    const Face faces[6] = {
        {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}},  {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
        {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}},  {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
        {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},   {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}},
    };
    for (const Face& f : faces) {
        const Vec3 c = f.n * h;
        const float su[4] = {-1, 1, 1, -1}, sv[4] = {-1, -1, 1, 1};
        std::uint16_t idx[4];
        for (int k = 0; k < 4; ++k) {
            idx[k] = m.vertex(c + f.u * (su[k] * h) + f.v * (sv[k] * h), f.n);
            m.uvs.push_back({(su[k] + 1) * 0.5f, (1 - sv[k]) * 0.5f});
        }
        m.tri(idx[0], idx[1], idx[2]);
        m.tri(idx[0], idx[2], idx[3]);
    }
    return m;
}

// UV sphere (no texture coordinates): `segments` around Y, `rings` from pole to pole,
// smooth normals, no degenerate triangles at the poles.
MeshData makeSphere(float radius, int segments, int rings) {
    MeshData m;
    const double pi = std::numbers::pi;
    for (int r = 0; r <= rings; ++r) {
        const double theta = pi * r / rings;  // 0 at +Y
        for (int s = 0; s <= segments; ++s) {
            const double phi = 2.0 * pi * s / segments;
            Vec3 n{static_cast<float>(std::sin(theta) * std::sin(phi)), static_cast<float>(std::cos(theta)),
                   static_cast<float>(std::sin(theta) * std::cos(phi))};
            if (r == 0 || r == rings) {
                n = {0.0f, r == 0 ? 1.0f : -1.0f, 0.0f};
            }
            m.vertex(n * radius, n);
        }
    }
    const int n = segments + 1;
    for (int r = 0; r < rings; ++r) {
        for (int s = 0; s < segments; ++s) {
            const auto a = static_cast<std::uint16_t>(r * n + s);        // upper row, phi_s
            const auto b = static_cast<std::uint16_t>(r * n + s + 1);    // upper row, phi_s+1
            const auto c = static_cast<std::uint16_t>((r + 1) * n + s);  // lower row
            const auto d = static_cast<std::uint16_t>((r + 1) * n + s + 1);
            // phi grows counter-clockwise seen from +Y (from +Z towards +X); seen from
            // outside, "down then along phi" is counter-clockwise.
            if (r != 0) {
                m.tri(a, c, b);
            }
            if (r != rings - 1) {
                m.tri(b, c, d);
            }
        }
    }
    return m;
}

// Square pyramid, base `base` wide on y = 0, apex at `height`, flat normals, 16 vertices,
// COLOR_0 per corner (shared across faces so the colours blend continuously).
MeshData makePyramid(float base, float height) {
    MeshData m;
    const float h = base * 0.5f;
    const Vec3 corner[4] = {{-h, 0, h}, {h, 0, h}, {h, 0, -h}, {-h, 0, -h}};  // CCW from above
    const Vec3 apex{0, height, 0};
    const std::array<std::uint8_t, 4> cornerColor[4] = {
        {{230, 40, 40, 255}}, {{250, 200, 30, 255}}, {{40, 190, 70, 255}}, {{40, 90, 230, 255}}};
    const std::array<std::uint8_t, 4> apexColor{{255, 255, 255, 255}};
    for (int k = 0; k < 4; ++k) {
        const Vec3 p0 = corner[k], p1 = corner[(k + 1) % 4];
        const Vec3 n = normalize(cross(p1 - p0, apex - p0));
        const auto i0 = m.vertex(p0, n);
        const auto i1 = m.vertex(p1, n);
        const auto i2 = m.vertex(apex, n);
        m.colors.insert(m.colors.end(), {cornerColor[k], cornerColor[(k + 1) % 4], apexColor});
        m.tri(i0, i1, i2);
    }
    std::uint16_t b[4];
    for (int k = 0; k < 4; ++k) {
        b[k] = m.vertex(corner[k], {0, -1, 0});
        m.colors.push_back(cornerColor[k]);
    }
    // Seen from below (−Y) the corners run clockwise, so reverse them.
    m.tri(b[0], b[3], b[2]);
    m.tri(b[0], b[2], b[1]);
    return m;
}

// Self-check: unit normals, no degenerate triangles, and every triangle's CCW face normal
// agrees with the stored normals of its three vertices. Aborts on any mismatch.
void checkMesh(const std::string& name, const MeshData& m) {
    for (std::size_t i = 0; i < m.normals.size(); ++i) {
        if (std::abs(length(m.normals[i]) - 1.0f) > 1e-5f) {
            fail(name + ": normal " + std::to_string(i) + " is not unit length");
        }
    }
    if (!m.uvs.empty() && m.uvs.size() != m.positions.size()) {
        fail(name + ": TEXCOORD_0 count differs from POSITION count");
    }
    if (!m.colors.empty() && m.colors.size() != m.positions.size()) {
        fail(name + ": COLOR_0 count differs from POSITION count");
    }
    if (m.indices.size() % 3 != 0) {
        fail(name + ": index count is not a multiple of 3");
    }
    for (std::size_t t = 0; t < m.indices.size(); t += 3) {
        const std::uint16_t ia = m.indices[t], ib = m.indices[t + 1], ic = m.indices[t + 2];
        if (ia >= m.positions.size() || ib >= m.positions.size() || ic >= m.positions.size()) {
            fail(name + ": index out of range in triangle " + std::to_string(t / 3));
        }
        const Vec3 a = m.positions[ia], b = m.positions[ib], c = m.positions[ic];
        const Vec3 fn = cross(b - a, c - a);
        if (length(fn) < 1e-9f) {
            fail(name + ": degenerate triangle " + std::to_string(t / 3));
        }
        const Vec3 f = normalize(fn);
        for (const std::uint16_t i : {ia, ib, ic}) {
            if (dot(f, m.normals[i]) <= 0.0f) {
                fail(name + ": triangle " + std::to_string(t / 3) +
                     " is wound clockwise with respect to the normal of vertex " + std::to_string(i));
            }
        }
    }
}

// ---------------------------------------------------------------------------------------
// glTF writer: one binary buffer, one bufferView per accessor (non-interleaved)
// ---------------------------------------------------------------------------------------
constexpr int kFloat = 5126, kUnsignedByte = 5121, kUnsignedShort = 5123;
constexpr int kArrayBuffer = 34962, kElementArrayBuffer = 34963;

struct GltfBuilder {
    Json bufferViews = Json::array();
    Json accessors = Json::array();
    std::vector<std::uint8_t> bin;

    int addView(const void* data, std::size_t bytes, int target) {
        while (bin.size() % 4 != 0) {
            bin.push_back(0);
        }
        const std::size_t offset = bin.size();
        bin.resize(offset + bytes);
        std::memcpy(bin.data() + offset, data, bytes);
        Json view;
        view["buffer"] = 0;
        view["byteOffset"] = offset;
        view["byteLength"] = bytes;
        view["target"] = target;
        bufferViews.push_back(view);
        return static_cast<int>(bufferViews.size() - 1);
    }
    int addAccessor(Json accessor) {
        accessors.push_back(std::move(accessor));
        return static_cast<int>(accessors.size() - 1);
    }

    int vec3Accessor(const std::vector<Vec3>& v, bool withBounds) {
        std::vector<float> flat;
        flat.reserve(v.size() * 3);
        Vec3 lo{std::numeric_limits<float>::max(), std::numeric_limits<float>::max(),
                std::numeric_limits<float>::max()};
        Vec3 hi = lo * -1.0f;
        for (const Vec3& p : v) {
            flat.insert(flat.end(), {p.x, p.y, p.z});
            lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
            hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
        }
        Json a;
        a["bufferView"] = addView(flat.data(), flat.size() * sizeof(float), kArrayBuffer);
        a["componentType"] = kFloat;
        a["count"] = v.size();
        a["type"] = "VEC3";
        if (withBounds) {
            // The exact float values, so the validator's min/max check matches bit for bit.
            a["min"] = Json::array({static_cast<double>(lo.x), static_cast<double>(lo.y), static_cast<double>(lo.z)});
            a["max"] = Json::array({static_cast<double>(hi.x), static_cast<double>(hi.y), static_cast<double>(hi.z)});
        }
        return addAccessor(a);
    }
    int vec2Accessor(const std::vector<Vec2>& v) {
        std::vector<float> flat;
        flat.reserve(v.size() * 2);
        for (const Vec2& p : v) {
            flat.insert(flat.end(), {p.x, p.y});
        }
        Json a;
        a["bufferView"] = addView(flat.data(), flat.size() * sizeof(float), kArrayBuffer);
        a["componentType"] = kFloat;
        a["count"] = v.size();
        a["type"] = "VEC2";
        return addAccessor(a);
    }
    int colorAccessor(const std::vector<std::array<std::uint8_t, 4>>& v) {
        Json a;
        a["bufferView"] = addView(v.data(), v.size() * 4, kArrayBuffer);
        a["componentType"] = kUnsignedByte;
        a["normalized"] = true;
        a["count"] = v.size();
        a["type"] = "VEC4";
        return addAccessor(a);
    }
    int indexAccessor(const std::vector<std::uint16_t>& v) {
        Json a;
        a["bufferView"] = addView(v.data(), v.size() * sizeof(std::uint16_t), kElementArrayBuffer);
        a["componentType"] = kUnsignedShort;
        a["count"] = v.size();
        a["type"] = "SCALAR";
        return addAccessor(a);
    }

    Json primitive(const MeshData& m, int material) {
        Json attributes;
        attributes["POSITION"] = vec3Accessor(m.positions, true);
        attributes["NORMAL"] = vec3Accessor(m.normals, false);
        if (!m.uvs.empty()) {
            attributes["TEXCOORD_0"] = vec2Accessor(m.uvs);
        }
        if (!m.colors.empty()) {
            attributes["COLOR_0"] = colorAccessor(m.colors);
        }
        Json p;
        p["attributes"] = attributes;
        p["indices"] = indexAccessor(m.indices);
        p["material"] = material;
        p["mode"] = 4;
        return p;
    }
};

void writeFile(const std::filesystem::path& path, const void* data, std::size_t bytes) {
    std::ofstream f(path, std::ios::binary | std::ios::trunc);
    f.write(static_cast<const char*>(data), static_cast<std::streamsize>(bytes));
    if (!f) {
        fail("cannot write " + path.string());
    }
}

Json pbrMaterial(const std::string& name, std::array<double, 4> baseColor, double metallic, double roughness,
                 int baseColorTexture) {
    Json pbr;
    pbr["baseColorFactor"] = Json::array({baseColor[0], baseColor[1], baseColor[2], baseColor[3]});
    if (baseColorTexture >= 0) {
        pbr["baseColorTexture"] = Json{{"index", baseColorTexture}};
    }
    pbr["metallicFactor"] = metallic;
    pbr["roughnessFactor"] = roughness;
    Json m;
    m["name"] = name;
    m["pbrMetallicRoughness"] = pbr;
    return m;
}

// ---------------------------------------------------------------------------------------
// textured-lit.gltf
// ---------------------------------------------------------------------------------------
void makeTexturedLit(const std::filesystem::path& dir) {
    const std::string stem = "textured-lit";

    // Geometry (object space; placed by the node transforms below).
    const MeshData floor = makeFloor(10.0f, 10, 5.0f);  // 1 m cells, 2 m per texture repeat
    const MeshData crate = makeCube(0.5f);
    const MeshData sphere = makeSphere(0.5f, 32, 16);
    const MeshData pyramid = makePyramid(0.8f, 0.8f);
    checkMesh("Floor", floor);
    checkMesh("Crate", crate);
    checkMesh("Sphere", sphere);
    checkMesh("Pyramid", pyramid);

    // Layout (metres, +Y up, camera on the +Z side).
    const Vec3 cratePos{-0.95f, 0.5f, -0.25f};
    const Quat crateRot = axisAngleY(-30.0 * std::numbers::pi / 180.0);  // front face towards the Sun
    const Vec3 spherePos{0.95f, 0.5f, -0.45f};
    const Vec3 pyramidPos{0.15f, 0.0f, 0.85f};
    const Quat pyramidRot = axisAngleY(20.0 * std::numbers::pi / 180.0);

    // Sun: light travels right, down and away from the camera (comes from the upper left front).
    const Vec3 sunDir = normalize(Vec3{0.55f, -1.0f, -0.45f});
    const Quat sunRot = lookRotation(sunDir, {0, 1, 0});
    // Lamp: a point light above and in front of the sphere, on the right.
    const Vec3 lampPos{1.7f, 1.6f, 0.9f};
    const double lampIntensity = 2.0;  // ≈ d² for the nearby surfaces (attenuation 1/d²)

    const Vec3 eye{0.9f, 2.6f, 3.7f};
    const Vec3 target{0.0f, 0.35f, -0.1f};
    const Quat camRot = lookRotation(target - eye, {0, 1, 0});

    // Sanity: the rotations really point −Z where intended.
    const auto checkAim = [](const char* what, Quat q, Vec3 want) {
        const Vec3 got = rotate(q, {0, 0, -1});
        if (dot(got, normalize(want)) < 0.99999f) {
            fail(std::string(what) + ": look rotation does not point −Z along the wanted direction");
        }
    };
    checkAim("Sun", sunRot, sunDir);
    checkAim("Camera", camRot, target - eye);

    GltfBuilder b;
    Json meshes = Json::array();
    meshes.push_back(Json{{"name", "Floor"}, {"primitives", Json::array({b.primitive(floor, 0)})}});
    meshes.push_back(Json{{"name", "Crate"}, {"primitives", Json::array({b.primitive(crate, 1)})}});
    meshes.push_back(Json{{"name", "Sphere"}, {"primitives", Json::array({b.primitive(sphere, 2)})}});
    meshes.push_back(Json{{"name", "Pyramid"}, {"primitives", Json::array({b.primitive(pyramid, 3)})}});

    Json gltf;
    gltf["asset"] = Json{{"version", "2.0"}, {"generator", "Tessera MakeSampleScenes"},
                         {"copyright", "Tessera project, MIT licence"}};
    gltf["extensionsUsed"] = Json::array({"KHR_lights_punctual"});
    gltf["scene"] = 0;
    gltf["scenes"] = Json::array({Json{{"name", "Textured and lit still life"},
                                       {"nodes", Json::array({0, 1, 2, 3, 4, 5, 6})}}});

    Json nodes = Json::array();
    nodes.push_back(Json{{"name", "Floor"}, {"mesh", 0}});
    nodes.push_back(Json{{"name", "Crate"}, {"mesh", 1}, {"rotation", quatJson(crateRot)},
                         {"translation", vec3Json(cratePos)}});
    nodes.push_back(Json{{"name", "Sphere"}, {"mesh", 2}, {"translation", vec3Json(spherePos)}});
    nodes.push_back(Json{{"name", "Pyramid"}, {"mesh", 3}, {"rotation", quatJson(pyramidRot)},
                         {"translation", vec3Json(pyramidPos)}});
    nodes.push_back(Json{{"name", "Sun"}, {"rotation", quatJson(sunRot)},
                         {"extensions", Json{{"KHR_lights_punctual", Json{{"light", 0}}}}}});
    nodes.push_back(Json{{"name", "Lamp"}, {"translation", vec3Json(lampPos)},
                         {"extensions", Json{{"KHR_lights_punctual", Json{{"light", 1}}}}}});
    nodes.push_back(Json{{"name", "Camera"}, {"camera", 0}, {"rotation", quatJson(camRot)},
                         {"translation", vec3Json(eye)}});
    gltf["nodes"] = nodes;

    gltf["cameras"] = Json::array({Json{
        {"name", "Camera"},
        {"type", "perspective"},
        {"perspective", Json{{"yfov", 0.8}, {"znear", 0.1}, {"zfar", 100.0}}}}});

    gltf["meshes"] = meshes;
    gltf["materials"] = Json::array({
        pbrMaterial("FloorTiles", {1, 1, 1, 1}, 0.0, 1.0, 0),
        pbrMaterial("CrateWood", {1, 1, 1, 1}, 0.0, 0.9, 1),
        pbrMaterial("RedGloss", {0.7, 0.1, 0.08, 1}, 0.5, 0.35, -1),
        pbrMaterial("VertexColour", {1, 1, 1, 1}, 0.0, 1.0, -1),
    });

    constexpr int kLinear = 9729, kLinearMipmapLinear = 9987, kRepeat = 10497, kClampToEdge = 33071;
    gltf["textures"] = Json::array({Json{{"name", "FloorTiles"}, {"sampler", 0}, {"source", 0}},
                                    Json{{"name", "Crate"}, {"sampler", 1}, {"source", 1}}});
    gltf["images"] = Json::array({Json{{"name", "FloorTiles"}, {"uri", "floor-tiles.png"}},
                                  Json{{"name", "Crate"}, {"uri", "crate.png"}}});
    gltf["samplers"] = Json::array({
        Json{{"name", "Repeat"}, {"magFilter", kLinear}, {"minFilter", kLinearMipmapLinear}, {"wrapS", kRepeat},
             {"wrapT", kRepeat}},
        Json{{"name", "Clamp"}, {"magFilter", kLinear}, {"minFilter", kLinearMipmapLinear}, {"wrapS", kClampToEdge},
             {"wrapT", kClampToEdge}},
    });

    Json lights = Json::array();
    lights.push_back(Json{{"name", "Sun"}, {"type", "directional"}, {"color", Json::array({1.0, 0.95, 0.85})},
                          {"intensity", 0.8}});
    lights.push_back(Json{{"name", "Lamp"}, {"type", "point"}, {"color", Json::array({0.85, 0.9, 1.0})},
                          {"intensity", lampIntensity}});
    gltf["extensions"] = Json{{"KHR_lights_punctual", Json{{"lights", lights}}}};

    while (b.bin.size() % 4 != 0) {
        b.bin.push_back(0);
    }
    gltf["accessors"] = b.accessors;
    gltf["bufferViews"] = b.bufferViews;
    gltf["buffers"] = Json::array({Json{{"byteLength", b.bin.size()}, {"uri", stem + ".bin"}}});

    writeFile(dir / (stem + ".bin"), b.bin.data(), b.bin.size());
    const std::string text = gltf.dump(2) + "\n";
    writeFile(dir / (stem + ".gltf"), text.data(), text.size());
    writePng(dir / "floor-tiles.png", makeFloorTiles());
    writePng(dir / "crate.png", makeCrate());
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::cerr << "usage: tessera-make-assets OUTPUT_DIR\n";
        return 2;
    }
    const std::filesystem::path dir = argv[1];
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) {
        fail("cannot create " + dir.string() + ": " + ec.message());
    }
    makeTexturedLit(dir);
    std::cout << "wrote " << (dir / "textured-lit.gltf").string() << "\n";
    return 0;
}
