// The OSMesa reference backend (see MesaReference.h). Every draw sets the whole
// fixed-function state from its PipelineState and Uniforms, so no state leaks
// from one draw (or one render()) to the next; the context and the framebuffer
// objects are reused, because llvmpipe compiles code per state and per format.
#include "mesa/MesaReference.h"

#define GL_GLEXT_PROTOTYPES 1 // prototypes only for decltype; see GlFunctions
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <cstring>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <stdexcept>
#include <tuple>
#include <vector>

namespace tessera::test::mesa {
namespace {

// Entry points beyond GL 1.1, fetched with OSMesaGetProcAddress (libOSMesa need
// not export them). X(name): the member `name` holds "gl" name; its type is the
// prototype's (decltype is unevaluated, so nothing links against the symbol).
#define TESSERA_MESA_GL_FUNCTIONS(X)                                                                                   \
    X(ActiveTexture)                                                                                                   \
    X(ClientActiveTexture)                                                                                             \
    X(MultiTexCoord4f)                                                                                                 \
    X(BlendFuncSeparate)                                                                                               \
    X(BlendEquationSeparate)                                                                                           \
    X(BlendColor)                                                                                                      \
    X(StencilFuncSeparate)                                                                                             \
    X(StencilOpSeparate)                                                                                               \
    X(StencilMaskSeparate)                                                                                             \
    X(PointParameterf)                                                                                                 \
    X(PointParameterfv)                                                                                                \
    X(SampleCoverage)                                                                                                  \
    X(GenFramebuffers)                                                                                                 \
    X(DeleteFramebuffers)                                                                                              \
    X(BindFramebuffer)                                                                                                 \
    X(FramebufferTexture2D)                                                                                            \
    X(CheckFramebufferStatus)

struct GlFunctions {
#define TESSERA_MESA_DECLARE(name) decltype(&::gl##name) name = nullptr;
    TESSERA_MESA_GL_FUNCTIONS(TESSERA_MESA_DECLARE)
#undef TESSERA_MESA_DECLARE

    void load() {
#define TESSERA_MESA_LOAD(name)                                                                                        \
    name = reinterpret_cast<decltype(name)>(OSMesaGetProcAddress("gl" #name));                                         \
    if (!name) throw std::runtime_error("MesaReference: OSMesa has no gl" #name);
        TESSERA_MESA_GL_FUNCTIONS(TESSERA_MESA_LOAD)
#undef TESSERA_MESA_LOAD
    }
};

// --- Our enums → GL ------------------------------------------------------------

GLenum glCompare(rast::CompareFunc f) {
    static constexpr GLenum T[] = {GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL, GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS};
    return T[static_cast<int>(f)];
}

GLenum glBlendFactor(rast::BlendFactor f) {
    static constexpr GLenum T[] = {GL_ZERO,
                                   GL_ONE,
                                   GL_SRC_COLOR,
                                   GL_ONE_MINUS_SRC_COLOR,
                                   GL_DST_COLOR,
                                   GL_ONE_MINUS_DST_COLOR,
                                   GL_SRC_ALPHA,
                                   GL_ONE_MINUS_SRC_ALPHA,
                                   GL_DST_ALPHA,
                                   GL_ONE_MINUS_DST_ALPHA,
                                   GL_CONSTANT_COLOR,
                                   GL_ONE_MINUS_CONSTANT_COLOR,
                                   GL_CONSTANT_ALPHA,
                                   GL_ONE_MINUS_CONSTANT_ALPHA,
                                   GL_SRC_ALPHA_SATURATE};
    return T[static_cast<int>(f)];
}

GLenum glBlendEquation(rast::BlendEquation e) {
    static constexpr GLenum T[] = {GL_FUNC_ADD, GL_FUNC_SUBTRACT, GL_FUNC_REVERSE_SUBTRACT, GL_MIN, GL_MAX};
    return T[static_cast<int>(e)];
}

GLenum glStencilOpOf(rast::StencilOp op) {
    // INCR_WRAP / DECR_WRAP (OES_stencil_wrap) are core GL 1.4.
    static constexpr GLenum T[] = {GL_KEEP, GL_ZERO, GL_REPLACE, GL_INCR, GL_DECR, GL_INCR_WRAP, GL_DECR_WRAP, GL_INVERT};
    return T[static_cast<int>(op)];
}

GLenum glLogicOpOf(rast::LogicOp op) {
    // Same order as §4.1.9 table 4.3 (and GL's enum values 0x1500 + i).
    static constexpr GLenum T[] = {GL_CLEAR,         GL_AND,  GL_AND_REVERSE, GL_COPY,          GL_AND_INVERTED, GL_NOOP,
                                   GL_XOR,           GL_OR,   GL_NOR,         GL_EQUIV,         GL_INVERT,       GL_OR_REVERSE,
                                   GL_COPY_INVERTED, GL_OR_INVERTED, GL_NAND, GL_SET};
    return T[static_cast<int>(op)];
}

GLenum glPrimitive(rast::Primitive p) {
    static constexpr GLenum T[] = {GL_TRIANGLES, GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN, GL_POINTS,
                                   GL_LINES,     GL_LINE_STRIP,     GL_LINE_LOOP};
    return T[static_cast<int>(p)];
}

GLenum glTexEnvMode(rast::TexEnvMode m) {
    static constexpr GLenum T[] = {GL_REPLACE, GL_MODULATE, GL_DECAL, GL_BLEND, GL_ADD, GL_COMBINE};
    return T[static_cast<int>(m)];
}

GLenum glCombineFunc(rast::CombineFunc f) {
    static constexpr GLenum T[] = {GL_REPLACE, GL_MODULATE, GL_ADD,      GL_ADD_SIGNED,
                                   GL_INTERPOLATE, GL_SUBTRACT, GL_DOT3_RGB, GL_DOT3_RGBA};
    return T[static_cast<int>(f)];
}

GLenum glCombineSource(rast::CombineSource s) {
    static constexpr GLenum T[] = {GL_TEXTURE, GL_CONSTANT, GL_PRIMARY_COLOR, GL_PREVIOUS};
    return T[static_cast<int>(s)];
}

GLenum glCombineOperand(rast::CombineOperand o) {
    static constexpr GLenum T[] = {GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA};
    return T[static_cast<int>(o)];
}

GLenum glTexGenMode(rast::TexGenMode m) {
    static constexpr GLenum T[] = {GL_NONE, GL_OBJECT_LINEAR, GL_EYE_LINEAR, GL_SPHERE_MAP, GL_REFLECTION_MAP,
                                   GL_NORMAL_MAP};
    return T[static_cast<int>(m)];
}

GLenum glTexFilter(rast::TexFilter f) {
    static constexpr GLenum T[] = {GL_NEAREST, GL_LINEAR, GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_NEAREST,
                                   GL_NEAREST_MIPMAP_LINEAR, GL_LINEAR_MIPMAP_LINEAR};
    return T[static_cast<int>(f)];
}

GLenum glTexWrap(rast::TexWrap w) {
    static constexpr GLenum T[] = {GL_REPEAT, GL_CLAMP_TO_EDGE, GL_MIRRORED_REPEAT};
    return T[static_cast<int>(w)];
}

// --- Attachment formats --------------------------------------------------------

/// How one of our planes is stored in GL: the texture's internal format and the
/// client format/type whose bytes are exactly our layout (so upload and read-back
/// are copies).
struct PlaneFormat {
    GLenum internalFormat, format, type, attachment;
    int bytesPerPixel;
};

// The packed 16-bit types are native-endian words with R in the top bits, as
// ours are; RGB8's 3-byte rows need (UN)PACK_ALIGNMENT 1, which upload and
// read-back set.
PlaneFormat colorPlane(ColorFormat f) {
    switch (f) {
    case ColorFormat::RGBA8: return {GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, GL_COLOR_ATTACHMENT0, 4};
    case ColorFormat::RGB8: return {GL_RGB8, GL_RGB, GL_UNSIGNED_BYTE, GL_COLOR_ATTACHMENT0, 3};
    case ColorFormat::RGB565: return {GL_RGB565, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, GL_COLOR_ATTACHMENT0, 2};
    case ColorFormat::RGBA4444: return {GL_RGBA4, GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4, GL_COLOR_ATTACHMENT0, 2};
    case ColorFormat::RGBA5551: return {GL_RGB5_A1, GL_RGBA, GL_UNSIGNED_SHORT_5_5_5_1, GL_COLOR_ATTACHMENT0, 2};
    case ColorFormat::L8: return {GL_LUMINANCE8, GL_LUMINANCE, GL_UNSIGNED_BYTE, GL_COLOR_ATTACHMENT0, 1};
    case ColorFormat::A8: return {GL_ALPHA8, GL_ALPHA, GL_UNSIGNED_BYTE, GL_COLOR_ATTACHMENT0, 1};
    }
    throw std::invalid_argument("MesaReference: unknown colour format");
}

PlaneFormat depthPlane(rast::DepthFormat f) {
    switch (f) {
    case rast::DepthFormat::D16:
        return {GL_DEPTH_COMPONENT16, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT, GL_DEPTH_ATTACHMENT, 2};
    // GL_UNSIGNED_INT_24_8 is depth in the top 24 bits and stencil in the low 8: our D24S8 word.
    case rast::DepthFormat::D24S8:
        return {GL_DEPTH24_STENCIL8, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, GL_DEPTH_STENCIL_ATTACHMENT, 4};
    case rast::DepthFormat::D32F: return {GL_DEPTH_COMPONENT32F, GL_DEPTH_COMPONENT, GL_FLOAT, GL_DEPTH_ATTACHMENT, 4};
    // GL_FLOAT_32_UNSIGNED_INT_24_8_REV: the float depth, then a word with stencil in its low 8 bits.
    case rast::DepthFormat::D32FS8:
        return {GL_DEPTH32F_STENCIL8, GL_DEPTH_STENCIL, GL_FLOAT_32_UNSIGNED_INT_24_8_REV, GL_DEPTH_STENCIL_ATTACHMENT,
                8};
    }
    throw std::invalid_argument("MesaReference: unknown depth format");
}

std::string glErrorName(GLenum e) {
    switch (e) {
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    case GL_INVALID_FRAMEBUFFER_OPERATION: return "GL_INVALID_FRAMEBUFFER_OPERATION";
    default: {
        std::ostringstream s;
        s << "GL error 0x" << std::hex << e;
        return s.str();
    }
    }
}

void checkGl(const char* where) {
    const GLenum e = glGetError();
    if (e != GL_NO_ERROR) throw std::runtime_error(std::string("MesaReference: ") + glErrorName(e) + " in " + where);
}

void setEnabled(GLenum cap, bool on) {
    if (on)
        glEnable(cap);
    else
        glDisable(cap);
}

constexpr const char* DITHER_REFUSED =
    "MesaReference: dithering is refused, its patterns are the implementation's (GLES 1.1 §4.1.8)";

/// Rows reversed: our row 0 is the top row, GL's row 0 the bottom one.
std::vector<std::uint8_t> flipRows(const std::uint8_t* src, int width, int height, int bytesPerPixel) {
    const auto row = static_cast<std::size_t>(width) * static_cast<std::size_t>(bytesPerPixel);
    std::vector<std::uint8_t> out(row * static_cast<std::size_t>(height));
    for (int y = 0; y < height; ++y)
        std::memcpy(&out[static_cast<std::size_t>(height - 1 - y) * row], src + static_cast<std::size_t>(y) * row, row);
    return out;
}

/// Window rectangle (x, y, w, h) with origin top-left → GL's bottom-left origin.
std::array<GLint, 4> toGlRect(const std::array<int, 4>& r, int targetHeight) {
    const int w = std::max(r[2], 0), h = std::max(r[3], 0);
    return {r[0], targetHeight - r[1] - h, w, h};
}

} // namespace

struct MesaReference::Impl {
    OSMesaContext context = nullptr;
    std::array<std::uint8_t, 4> dummyBuffer{}; // the default framebuffer, never drawn to
    GlFunctions gl;
    std::string renderer;

    /// A framebuffer object with texture attachments of one target shape.
    struct Framebuffer {
        GLuint fbo = 0, color = 0, depth = 0;
    };
    using FramebufferKey = std::tuple<int, int, int, int>; // width, height, colour format, depth format (−1: none)
    std::map<FramebufferKey, Framebuffer> framebuffers;

    ~Impl() {
        if (!context) return;
        endTimedFrames();
        for (auto& [key, fb] : framebuffers) {
            gl.DeleteFramebuffers(1, &fb.fbo);
            glDeleteTextures(1, &fb.color);
            if (fb.depth) glDeleteTextures(1, &fb.depth);
        }
        OSMesaDestroyContext(context);
    }

    GLuint makeAttachmentTexture(int width, int height, const PlaneFormat& f) {
        GLuint tex = 0;
        glGenTextures(1, &tex);
        glBindTexture(GL_TEXTURE_2D, tex);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
        glTexImage2D(GL_TEXTURE_2D, 0, static_cast<GLint>(f.internalFormat), width, height, 0, f.format, f.type,
                     nullptr);
        checkGl("glTexImage2D (attachment)");
        return tex;
    }

    Framebuffer& framebufferFor(const TargetImage& t) {
        const FramebufferKey key{t.width, t.height, static_cast<int>(t.colorFormat),
                                 t.depthFormat ? static_cast<int>(*t.depthFormat) : -1};
        if (auto it = framebuffers.find(key); it != framebuffers.end()) return it->second;
        Framebuffer fb;
        gl.GenFramebuffers(1, &fb.fbo);
        gl.BindFramebuffer(GL_FRAMEBUFFER, fb.fbo);
        const PlaneFormat cf = colorPlane(t.colorFormat);
        fb.color = makeAttachmentTexture(t.width, t.height, cf);
        gl.FramebufferTexture2D(GL_FRAMEBUFFER, cf.attachment, GL_TEXTURE_2D, fb.color, 0);
        if (t.depthFormat) {
            const PlaneFormat df = depthPlane(*t.depthFormat);
            fb.depth = makeAttachmentTexture(t.width, t.height, df);
            gl.FramebufferTexture2D(GL_FRAMEBUFFER, df.attachment, GL_TEXTURE_2D, fb.depth, 0);
        }
        const GLenum status = gl.CheckFramebufferStatus(GL_FRAMEBUFFER);
        if (status != GL_FRAMEBUFFER_COMPLETE) {
            gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
            gl.DeleteFramebuffers(1, &fb.fbo);
            glDeleteTextures(1, &fb.color);
            if (fb.depth) glDeleteTextures(1, &fb.depth);
            std::ostringstream s;
            s << "MesaReference: framebuffer " << name(t.colorFormat) << " + "
              << (t.depthFormat ? name(*t.depthFormat) : "no depth") << " incomplete (0x" << std::hex << status << ")";
            throw std::runtime_error(s.str());
        }
        checkGl("framebuffer setup");
        return framebuffers.emplace(key, fb).first->second;
    }

    // --- Initial contents and read-back (plain copies in both directions) ----------

    void upload(const TargetImage& t, const Framebuffer& fb) {
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        const PlaneFormat cf = colorPlane(t.colorFormat);
        const auto color = flipRows(t.color.data(), t.width, t.height, cf.bytesPerPixel);
        glBindTexture(GL_TEXTURE_2D, fb.color);
        glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, t.width, t.height, cf.format, cf.type, color.data());
        checkGl("glTexSubImage2D (colour)");
        if (!t.depthFormat) return;
        const PlaneFormat df = depthPlane(*t.depthFormat);
        std::vector<std::uint8_t> packed(t.pixelCount() * static_cast<std::size_t>(df.bytesPerPixel));
        switch (*t.depthFormat) {
        case rast::DepthFormat::D16: std::memcpy(packed.data(), t.depth16.data(), packed.size()); break;
        case rast::DepthFormat::D24S8: std::memcpy(packed.data(), t.depth24s8.data(), packed.size()); break;
        case rast::DepthFormat::D32F: std::memcpy(packed.data(), t.depth32f.data(), packed.size()); break;
        case rast::DepthFormat::D32FS8:
            for (std::size_t i = 0; i < t.pixelCount(); ++i) {
                const std::uint32_t s = t.stencil8[i];
                std::memcpy(&packed[i * 8], &t.depth32f[i], 4);
                std::memcpy(&packed[i * 8 + 4], &s, 4);
            }
            break;
        }
        const auto flipped = flipRows(packed.data(), t.width, t.height, df.bytesPerPixel);
        glBindTexture(GL_TEXTURE_2D, fb.depth);
        glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, t.width, t.height, df.format, df.type, flipped.data());
        checkGl("glTexSubImage2D (depth/stencil)");
    }

    void readBack(TargetImage& t) {
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        glReadBuffer(GL_COLOR_ATTACHMENT0);
        const PlaneFormat cf = colorPlane(t.colorFormat);
        std::vector<std::uint8_t> buf(t.color.size());
        glReadPixels(0, 0, t.width, t.height, cf.format, cf.type, buf.data());
        checkGl("glReadPixels (colour)");
        t.color = flipRows(buf.data(), t.width, t.height, cf.bytesPerPixel);
        if (!t.depthFormat) return;
        const PlaneFormat df = depthPlane(*t.depthFormat);
        buf.assign(t.pixelCount() * static_cast<std::size_t>(df.bytesPerPixel), 0);
        glReadPixels(0, 0, t.width, t.height, df.format, df.type, buf.data());
        checkGl("glReadPixels (depth/stencil)");
        const auto packed = flipRows(buf.data(), t.width, t.height, df.bytesPerPixel);
        switch (*t.depthFormat) {
        case rast::DepthFormat::D16: std::memcpy(t.depth16.data(), packed.data(), packed.size()); break;
        case rast::DepthFormat::D24S8: std::memcpy(t.depth24s8.data(), packed.data(), packed.size()); break;
        case rast::DepthFormat::D32F: std::memcpy(t.depth32f.data(), packed.data(), packed.size()); break;
        case rast::DepthFormat::D32FS8:
            for (std::size_t i = 0; i < t.pixelCount(); ++i) {
                std::uint32_t s = 0;
                std::memcpy(&t.depth32f[i], &packed[i * 8], 4);
                std::memcpy(&s, &packed[i * 8 + 4], 4);
                t.stencil8[i] = static_cast<std::uint8_t>(s & 0xFFu);
            }
            break;
        }
    }

    // --- Operations ---------------------------------------------------------------

    void viewport(const rast::Viewport& v, int targetHeight) {
        glViewport(v.x, targetHeight - v.y - v.height, v.width, v.height);
        glDepthRange(v.depthNear, v.depthFar);
    }

    void clear(const rast::ClearParams& p, const TargetImage& t) {
        // glClear obeys the scissor, the colour mask, the depth mask and the stencil
        // write mask (and dithering): set all of them to what ClearParams says.
        setEnabled(GL_SCISSOR_TEST, p.scissorTest);
        if (p.scissorTest) {
            const auto r = toGlRect(p.scissor, t.height);
            glScissor(r[0], r[1], r[2], r[3]);
        }
        if (p.dither) throw std::invalid_argument(DITHER_REFUSED);
        glDisable(GL_DITHER);
        glColorMask(p.colorWriteMask[0], p.colorWriteMask[1], p.colorWriteMask[2], p.colorWriteMask[3]);
        glDepthMask(GL_TRUE);
        glStencilMask(0xFF);
        glClearColor(p.colorValue[0], p.colorValue[1], p.colorValue[2], p.colorValue[3]);
        glClearDepth(p.depthValue);
        glClearStencil(p.stencilValue);
        GLbitfield bits = 0;
        if (p.color) bits |= GL_COLOR_BUFFER_BIT;
        if (p.depth && t.depthFormat) bits |= GL_DEPTH_BUFFER_BIT;
        if (p.stencil && t.hasStencil()) bits |= GL_STENCIL_BUFFER_BIT;
        if (bits) glClear(bits);
        checkGl("glClear");
    }

    using TextureCache = std::map<const rast::Texture*, GLuint>;

    GLuint textureObject(const rast::Texture& tex, TextureCache& cache) {
        if (auto it = cache.find(&tex); it != cache.end()) return it->second;
        GLenum internal = GL_RGBA8;
        switch (tex.format()) {
        case rast::TextureFormat::Alpha: internal = GL_ALPHA8; break;
        case rast::TextureFormat::Luminance: internal = GL_LUMINANCE8; break;
        case rast::TextureFormat::LuminanceAlpha: internal = GL_LUMINANCE8_ALPHA8; break;
        case rast::TextureFormat::RGB: internal = GL_RGB8; break;
        case rast::TextureFormat::RGBA: internal = GL_RGBA8; break;
        }
        GLuint id = 0;
        glGenTextures(1, &id);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        if (tex.isCube()) {
            // Our face order is GL's (+X, −X, +Y, −Y, +Z, −Z), rows from t = 0.
            glBindTexture(GL_TEXTURE_CUBE_MAP, id);
            for (int f = 0; f < 6; ++f)
                for (int i = 0; i < tex.levelCount(); ++i) {
                    const rast::MipLevel& l = tex.faceLevel(f, i);
                    glTexImage2D(static_cast<GLenum>(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f), i,
                                 static_cast<GLint>(internal), l.width, l.height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                                 l.texels.data());
                }
            glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAX_LEVEL, tex.levelCount() - 1);
            checkGl("cube texture upload");
            cache.emplace(&tex, id);
            return id;
        }
        glBindTexture(GL_TEXTURE_2D, id);
        // Our texel rows start at t = 0, as GL's do; luminance is replicated in R, G
        // and B and GL's RGBA → L conversion takes R (so no flip, no repacking).
        for (int i = 0; i < tex.levelCount(); ++i) {
            const rast::MipLevel& l = tex.level(i);
            glTexImage2D(GL_TEXTURE_2D, i, static_cast<GLint>(internal), l.width, l.height, 0, GL_RGBA,
                         GL_UNSIGNED_BYTE, l.texels.data());
        }
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, tex.levelCount() - 1);
        checkGl("texture upload");
        cache.emplace(&tex, id);
        return id;
    }

    /// checkIndices false skips the index range check, for timed frames whose
    /// operations were checked once by beginFrames().
    void draw(const rast::DrawCommand& cmd, const TargetImage& t, TextureCache& textures,
              bool checkIndices = true) {
        const rast::PipelineState& st = cmd.state;
        const rast::Uniforms& u = cmd.uniforms;
        const rast::VertexInput& in = cmd.vertices;
        if (in.pointSize.data)
            throw std::invalid_argument("MesaReference: OES_point_size_array streams have no desktop GL equivalent");
        if (!in.position.data) throw std::invalid_argument("MesaReference: a draw needs a position stream");
        if (st.dither) throw std::invalid_argument(DITHER_REFUSED);
        if (st.perPixelLighting)
            throw std::invalid_argument("MesaReference: per-pixel lighting has no fixed-function GL equivalent");
        if (st.fog != rast::FogMode::None && st.fogDistance == rast::FogDistance::Radial)
            throw std::invalid_argument("MesaReference: radial fog distance (NV_fog_distance) is not mapped");

        // Eye-space inputs (lights, clip planes) are given with an identity
        // model-view: GL transforms them by the current one when they are set.
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        lighting(st, u);
        for (int i = 0; i < rast::MAX_CLIP_PLANES; ++i) {
            const bool on = (st.clipPlaneMask >> i) & 1u;
            setEnabled(static_cast<GLenum>(GL_CLIP_PLANE0 + i), on);
            const auto& p = u.clipPlanes[static_cast<std::size_t>(i)];
            const GLdouble eq[4] = {p[0], p[1], p[2], p[3]};
            glClipPlane(static_cast<GLenum>(GL_CLIP_PLANE0 + i), eq);
        }
        glLoadMatrixf(u.modelView.data());
        glMatrixMode(GL_PROJECTION);
        glLoadMatrixf(u.projection.data());

        // Current attributes: set after COLOR_MATERIAL is set up, so that the
        // current colour feeds the material as it does in our vertex stage.
        glColor4fv(u.color.data());
        glNormal3fv(u.normal.data());

        // Rasterization (§3.3–3.5).
        setEnabled(GL_CULL_FACE, st.cull != rast::CullMode::None);
        glCullFace(st.cull == rast::CullMode::Front ? GL_FRONT : GL_BACK);
        glFrontFace(st.frontFace == rast::FrontFace::CCW ? GL_CCW : GL_CW);
        glShadeModel(st.shadeModel == rast::ShadeModel::Flat ? GL_FLAT : GL_SMOOTH);
        glHint(GL_PERSPECTIVE_CORRECTION_HINT, st.perspectiveCorrection ? GL_NICEST : GL_FASTEST);
        glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
        setEnabled(GL_POLYGON_OFFSET_FILL, st.depthOffsetFactor != 0.0f || st.depthOffsetUnits != 0.0f);
        glPolygonOffset(st.depthOffsetFactor, st.depthOffsetUnits);
        glDisable(GL_POINT_SMOOTH);
        glDisable(GL_LINE_SMOOTH);
        glDisable(GL_POLYGON_SMOOTH);
        glPointSize(u.pointSize);
        gl.PointParameterf(GL_POINT_SIZE_MIN, u.pointSizeMin);
        gl.PointParameterf(GL_POINT_SIZE_MAX, u.pointSizeMax);
        gl.PointParameterf(GL_POINT_FADE_THRESHOLD_SIZE, u.pointFadeThresholdSize);
        gl.PointParameterfv(GL_POINT_DISTANCE_ATTENUATION, u.pointDistanceAttenuation.data());
        // OES_point_sprite: t = 0 on the top row, which is GL's default origin.
        setEnabled(GL_POINT_SPRITE, st.pointSprite);
        glLineWidth(u.lineWidth);

        textureUnits(st, u, in, textures);
        fog(st, u);
        fragmentOps(st, u, t);
        checkGl("draw state");

        // Vertex streams as client arrays.
        glEnableClientState(GL_VERTEX_ARRAY);
        glVertexPointer(in.position.components, GL_FLOAT, in.position.stride * 4, in.position.data);
        if (in.normal.data) {
            glEnableClientState(GL_NORMAL_ARRAY);
            glNormalPointer(GL_FLOAT, in.normal.stride * 4, in.normal.data);
        } else {
            glDisableClientState(GL_NORMAL_ARRAY);
        }
        if (in.color.data) {
            glEnableClientState(GL_COLOR_ARRAY);
            glColorPointer(in.color.components, GL_FLOAT, in.color.stride * 4, in.color.data);
        } else {
            glDisableClientState(GL_COLOR_ARRAY);
        }
        for (int i = 0; i < rast::MAX_TEXTURE_UNITS; ++i) {
            const rast::VertexStream& s = in.texCoords[static_cast<std::size_t>(i)];
            gl.ClientActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + i));
            if (s.data) {
                glEnableClientState(GL_TEXTURE_COORD_ARRAY);
                glTexCoordPointer(s.components, GL_FLOAT, s.stride * 4, s.data);
            } else {
                glDisableClientState(GL_TEXTURE_COORD_ARRAY);
            }
        }
        checkGl("vertex arrays");

        if (cmd.indices) {
            // We drop primitives naming an index ≥ vertexCount; GL would read
            // past the arrays, so such input cannot be compared.
            for (int i = 0; checkIndices && i < cmd.indexCount; ++i)
                if (cmd.indices[i] >= static_cast<std::uint32_t>(in.vertexCount))
                    throw std::invalid_argument("MesaReference: index out of range (Tessera drops the primitive, GL "
                                                "reads out of bounds)");
            glDrawElements(glPrimitive(cmd.primitive), cmd.indexCount, GL_UNSIGNED_INT, cmd.indices);
        } else {
            glDrawArrays(glPrimitive(cmd.primitive), 0, cmd.indexCount);
        }
        checkGl("glDraw*");
    }

    void lighting(const rast::PipelineState& st, const rast::Uniforms& u) {
        setEnabled(GL_LIGHTING, st.lighting);
        for (int i = 0; i < rast::MAX_LIGHTS; ++i) {
            const auto light = static_cast<GLenum>(GL_LIGHT0 + i);
            const rast::LightParams& l = u.lights[static_cast<std::size_t>(i)];
            setEnabled(light, st.lighting && i < st.lightCount);
            glLightfv(light, GL_POSITION, l.position.data());
            glLightfv(light, GL_AMBIENT, l.ambient.data());
            glLightfv(light, GL_DIFFUSE, l.diffuse.data());
            glLightfv(light, GL_SPECULAR, l.specular.data());
            glLightfv(light, GL_SPOT_DIRECTION, l.spotDirection.data());
            glLightf(light, GL_SPOT_EXPONENT, l.spotExponent);
            glLightf(light, GL_SPOT_CUTOFF, l.spotCutoff);
            glLightf(light, GL_CONSTANT_ATTENUATION, l.constantAttenuation);
            glLightf(light, GL_LINEAR_ATTENUATION, l.linearAttenuation);
            glLightf(light, GL_QUADRATIC_ATTENUATION, l.quadraticAttenuation);
        }
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, u.lightModelAmbient.data());
        glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, st.twoSidedLighting ? 1 : 0);
        glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, st.localViewer ? 1 : 0);
        // GLES 1.1 has no separate specular colour.
        glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
        glDisable(GL_COLOR_MATERIAL); // so the material below is not overwritten by the current colour
        const rast::MaterialParams& m = u.material;
        glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, m.ambient.data());
        glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, m.diffuse.data());
        glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, m.specular.data());
        glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, m.emission.data());
        glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, m.shininess);
        glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
        setEnabled(GL_COLOR_MATERIAL, st.colorMaterial);
        setEnabled(GL_NORMALIZE, st.normalize);
        setEnabled(GL_RESCALE_NORMAL, st.rescaleNormal);
    }

    /// glTexGen for the active unit: our one mode per unit on the coordinates it
    /// generates (linear: s, t, r, q; sphere: s, t; reflection and normal: s, t, r),
    /// the others from the current texture coordinate (0, 0, 0, 1) — which is ours
    /// only without a stream, so texgen with a partial mode and a stream is refused.
    /// Eye planes are ours in eye space: set under an identity model-view.
    void texGen(const rast::TextureUnitState& unit, const std::array<rast::Vec4, 4>& planes, bool on, bool stream) {
        static constexpr GLenum COORD[4] = {GL_S, GL_T, GL_R, GL_Q};
        static constexpr GLenum ENABLE[4] = {GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R, GL_TEXTURE_GEN_Q};
        const rast::TexGenMode m = on ? unit.texGen : rast::TexGenMode::None;
        const int generated = m == rast::TexGenMode::None                                     ? 0
                              : m == rast::TexGenMode::SphereMap                              ? 2
                              : m == rast::TexGenMode::ObjectLinear || m == rast::TexGenMode::EyeLinear ? 4
                                                                                              : 3;
        if (generated > 0 && generated < 4 && stream)
            throw std::invalid_argument("MesaReference: sphere, reflection or normal map texgen with a texCoord "
                                        "stream (GL reads the stream's r, q; Tessera uses 0, 1)");
        glMatrixMode(GL_MODELVIEW);
        glPushMatrix();
        glLoadIdentity();
        for (int c = 0; c < 4; ++c) {
            setEnabled(ENABLE[c], c < generated);
            if (c >= generated) continue;
            glTexGeni(COORD[c], GL_TEXTURE_GEN_MODE, static_cast<GLint>(glTexGenMode(m)));
            const auto& p = planes[static_cast<std::size_t>(c)];
            if (m == rast::TexGenMode::ObjectLinear) glTexGenfv(COORD[c], GL_OBJECT_PLANE, p.data());
            if (m == rast::TexGenMode::EyeLinear) glTexGenfv(COORD[c], GL_EYE_PLANE, p.data());
        }
        glPopMatrix();
        glMatrixMode(GL_TEXTURE);
        checkGl("glTexGen");
    }

    /// GL_COMBINE's sources, operands and scales (GL 1.3 names).
    void combine(const rast::TextureUnitState& unit) {
        if (unit.envMode != rast::TexEnvMode::Combine) return;
        static constexpr GLenum SRC_RGB[3] = {GL_SOURCE0_RGB, GL_SOURCE1_RGB, GL_SOURCE2_RGB};
        static constexpr GLenum SRC_ALPHA[3] = {GL_SOURCE0_ALPHA, GL_SOURCE1_ALPHA, GL_SOURCE2_ALPHA};
        static constexpr GLenum OP_RGB[3] = {GL_OPERAND0_RGB, GL_OPERAND1_RGB, GL_OPERAND2_RGB};
        static constexpr GLenum OP_ALPHA[3] = {GL_OPERAND0_ALPHA, GL_OPERAND1_ALPHA, GL_OPERAND2_ALPHA};
        const rast::TexCombine& c = unit.combineRgb;
        const rast::TexCombine& a = unit.combineAlpha;
        if (a.func == rast::CombineFunc::Dot3Rgb || a.func == rast::CombineFunc::Dot3Rgba)
            throw std::invalid_argument("MesaReference: DOT3 in the alpha combiner is not GL");
        for (int scale : {int(c.scale), int(a.scale)})
            if (scale != 1 && scale != 2 && scale != 4)
                throw std::invalid_argument("MesaReference: GL_RGB_SCALE/GL_ALPHA_SCALE " + std::to_string(scale) +
                                            " is not 1, 2 or 4");
        glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, static_cast<GLint>(glCombineFunc(c.func)));
        glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, static_cast<GLint>(glCombineFunc(a.func)));
        for (std::size_t i = 0; i < 3; ++i) {
            glTexEnvi(GL_TEXTURE_ENV, SRC_RGB[i], static_cast<GLint>(glCombineSource(c.source[i])));
            glTexEnvi(GL_TEXTURE_ENV, OP_RGB[i], static_cast<GLint>(glCombineOperand(c.operand[i])));
            glTexEnvi(GL_TEXTURE_ENV, SRC_ALPHA[i], static_cast<GLint>(glCombineSource(a.source[i])));
            if (a.operand[i] == rast::CombineOperand::SrcColor || a.operand[i] == rast::CombineOperand::OneMinusSrcColor)
                throw std::invalid_argument("MesaReference: colour operands in the alpha combiner are not GL");
            glTexEnvi(GL_TEXTURE_ENV, OP_ALPHA[i], static_cast<GLint>(glCombineOperand(a.operand[i])));
        }
        glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, static_cast<float>(c.scale));
        glTexEnvf(GL_TEXTURE_ENV, GL_ALPHA_SCALE, static_cast<float>(a.scale));
        checkGl("GL_COMBINE");
    }

    void textureUnits(const rast::PipelineState& st, const rast::Uniforms& u, const rast::VertexInput& in,
                      TextureCache& textures) {
        for (int i = 0; i < rast::MAX_TEXTURE_UNITS; ++i) {
            const auto k = static_cast<std::size_t>(i);
            const rast::TextureUnitState& unit = st.textureUnits[k];
            gl.ActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + i));
            glMatrixMode(GL_TEXTURE);
            glLoadMatrixf(u.textureMatrices[k].data());
            // A unit samples only with a texture of its target and coordinates
            // (PipelineState.h): a stream or generated ones.
            const bool cube = unit.target == rast::TexTarget::CubeMap;
            const bool on = unit.enabled && u.textures[k] && u.textures[k]->isCube() == cube &&
                            (in.texCoords[k].data || unit.texGen != rast::TexGenMode::None);
            setEnabled(GL_TEXTURE_2D, on && !cube);
            setEnabled(GL_TEXTURE_CUBE_MAP, on && cube);
            glTexEnvi(GL_POINT_SPRITE, GL_COORD_REPLACE, unit.coordReplace ? GL_TRUE : GL_FALSE);
            // The current texture coordinate, our default for a missing stream.
            gl.MultiTexCoord4f(static_cast<GLenum>(GL_TEXTURE0 + i), 0, 0, 0, 1);
            texGen(unit, u.texGenPlanes[k], on, in.texCoords[k].data != nullptr);
            if (!on) continue;
            const GLenum target = cube ? GL_TEXTURE_CUBE_MAP : GL_TEXTURE_2D;
            glBindTexture(target, textureObject(*u.textures[k], textures));
            glTexParameteri(target, GL_TEXTURE_MIN_FILTER, static_cast<GLint>(glTexFilter(unit.minFilter)));
            glTexParameteri(target, GL_TEXTURE_MAG_FILTER,
                            unit.magFilter == rast::TexFilter::Nearest ? GL_NEAREST : GL_LINEAR);
            // Cube maps: CLAMP_TO_EDGE whatever the unit's wraps (Sampler.h).
            glTexParameteri(target, GL_TEXTURE_WRAP_S, static_cast<GLint>(cube ? GL_CLAMP_TO_EDGE : glTexWrap(unit.wrapS)));
            glTexParameteri(target, GL_TEXTURE_WRAP_T, static_cast<GLint>(cube ? GL_CLAMP_TO_EDGE : glTexWrap(unit.wrapT)));
            if (cube) glTexParameteri(target, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
            glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, static_cast<GLint>(glTexEnvMode(unit.envMode)));
            glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, u.envColors[k].data());
            combine(unit);
        }
        gl.ActiveTexture(GL_TEXTURE0);
        glMatrixMode(GL_MODELVIEW);
    }

    void fog(const rast::PipelineState& st, const rast::Uniforms& u) {
        setEnabled(GL_FOG, st.fog != rast::FogMode::None);
        switch (st.fog) {
        case rast::FogMode::None: break;
        case rast::FogMode::Linear: glFogi(GL_FOG_MODE, GL_LINEAR); break;
        case rast::FogMode::Exp: glFogi(GL_FOG_MODE, GL_EXP); break;
        case rast::FogMode::Exp2: glFogi(GL_FOG_MODE, GL_EXP2); break;
        }
        // The fragment's depth as the fog coordinate: Mesa uses |z_eye| for it, our
        // distance; per fragment (the NICEST hint), as we evaluate it.
        glFogi(GL_FOG_COORD_SRC, GL_FRAGMENT_DEPTH);
        // fogPerVertex as the FASTEST hint; how Mesa honours the hint is its own.
        glHint(GL_FOG_HINT, st.fogPerVertex ? GL_FASTEST : GL_NICEST);
        glFogfv(GL_FOG_COLOR, u.fogColor.data());
        glFogf(GL_FOG_START, u.fogStart);
        glFogf(GL_FOG_END, u.fogEnd);
        glFogf(GL_FOG_DENSITY, u.fogDensity);
    }

    void fragmentOps(const rast::PipelineState& st, const rast::Uniforms& u, const TargetImage& t) {
        // Scissor (§4.1.2), integer, origin converted to GL's bottom-left.
        setEnabled(GL_SCISSOR_TEST, st.scissorTest);
        const auto r = toGlRect(u.scissor, t.height);
        glScissor(r[0], r[1], r[2], r[3]);

        // Alpha test (§4.1.4).
        setEnabled(GL_ALPHA_TEST, st.alphaFunc != rast::CompareFunc::Always);
        glAlphaFunc(glCompare(st.alphaFunc), u.alphaRef);

        // Stencil (§4.1.5): off without a stencil plane, as ours is.
        setEnabled(GL_STENCIL_TEST, st.stencil.enabled && t.hasStencil());
        const rast::StencilFaceState* faces[2] = {&st.stencil.front, &st.stencil.back};
        for (int f = 0; f < 2; ++f) {
            const GLenum face = f == 0 ? GL_FRONT : GL_BACK;
            const auto& v = u.stencil[static_cast<std::size_t>(f)];
            gl.StencilFuncSeparate(face, glCompare(faces[f]->func), v.ref, v.valueMask);
            gl.StencilOpSeparate(face, glStencilOpOf(faces[f]->fail), glStencilOpOf(faces[f]->depthFail),
                                 glStencilOpOf(faces[f]->depthPass));
            gl.StencilMaskSeparate(face, v.writeMask);
        }

        // Depth (§4.1.6). M3G writes depth with the test disabled; a disabled GL
        // depth test writes nothing, so that case is the test enabled with ALWAYS.
        const bool hasDepth = t.depthFormat.has_value();
        if (hasDepth && st.depthTest) {
            glEnable(GL_DEPTH_TEST);
            glDepthFunc(glCompare(st.depthFunc));
            glDepthMask(st.depthWrite ? GL_TRUE : GL_FALSE);
        } else if (hasDepth && st.depthWrite) {
            glEnable(GL_DEPTH_TEST);
            glDepthFunc(GL_ALWAYS);
            glDepthMask(GL_TRUE);
        } else {
            glDisable(GL_DEPTH_TEST);
            glDepthMask(GL_FALSE);
        }

        // Multisample fragment operations (§4.1.3). The targets are single-sampled
        // (the framebuffer has no sample buffers), so GL skips them, as we do
        // with Surfaces::samples = 1; set anyway, so that a draw enabling them
        // checks that both ignore them.
        setEnabled(GL_MULTISAMPLE, st.multisample);
        setEnabled(GL_SAMPLE_ALPHA_TO_COVERAGE, st.sampleAlphaToCoverage);
        setEnabled(GL_SAMPLE_ALPHA_TO_ONE, st.sampleAlphaToOne);
        setEnabled(GL_SAMPLE_COVERAGE, st.sampleCoverage);
        gl.SampleCoverage(u.sampleCoverageValue, u.sampleCoverageInvert ? GL_TRUE : GL_FALSE);

        // Blending (§4.1.7) or the logic op (§4.1.9), which replaces it.
        setEnabled(GL_BLEND, st.blend.enabled);
        gl.BlendFuncSeparate(glBlendFactor(st.blend.srcColor), glBlendFactor(st.blend.dstColor),
                             glBlendFactor(st.blend.srcAlpha), glBlendFactor(st.blend.dstAlpha));
        gl.BlendEquationSeparate(glBlendEquation(st.blend.colorEquation), glBlendEquation(st.blend.alphaEquation));
        gl.BlendColor(u.blendColor[0], u.blendColor[1], u.blendColor[2], u.blendColor[3]);
        setEnabled(GL_COLOR_LOGIC_OP, st.logicOpEnabled);
        glLogicOp(glLogicOpOf(st.logicOp));
        glDisable(GL_DITHER); // refused in draw(): the dither patterns are the implementation's (§4.1.8)
        glColorMask(st.colorWriteMask[0], st.colorWriteMask[1], st.colorWriteMask[2], st.colorWriteMask[3]);
    }

    void makeCurrent() {
        if (!OSMesaMakeCurrent(context, dummyBuffer.data(), GL_UNSIGNED_BYTE, 1, 1))
            throw std::runtime_error("MesaReference: OSMesaMakeCurrent failed");
    }

    /// The operations into `fb`, the viewport starting as the whole target.
    void run(const TargetImage& target, const Framebuffer& fb, std::span<const Operation> operations,
             TextureCache& textures, bool checkIndices) {
        gl.BindFramebuffer(GL_FRAMEBUFFER, fb.fbo);
        glDrawBuffer(GL_COLOR_ATTACHMENT0);
        rast::Viewport full;
        full.width = target.width;
        full.height = target.height;
        viewport(full, target.height);
        for (const Operation& op : operations) {
            if (const auto* v = std::get_if<rast::Viewport>(&op))
                viewport(*v, target.height);
            else if (const auto* c = std::get_if<rast::ClearParams>(&op))
                clear(*c, target);
            else
                draw(std::get<rast::DrawCommand>(op), target, textures, checkIndices);
        }
    }

    /// The series between beginFrames() and endFrames(): its textures stay
    /// uploaded from one frame to the next.
    struct TimedFrames {
        const TargetImage* target = nullptr;
        const Framebuffer* framebuffer = nullptr; // framebuffers never erases, so this stays valid
        std::span<const Operation> operations;
        TextureCache textures;
    };
    std::optional<TimedFrames> timed;

    void endTimedFrames() {
        if (!timed) return;
        for (auto& [tex, id] : timed->textures)
            glDeleteTextures(1, &id);
        timed.reset();
    }
};

MesaReference::MesaReference() : impl_(std::make_unique<Impl>()) {
    // A compatibility context of the highest version Mesa offers: the
    // fixed-function pipeline plus framebuffer objects and separate stencil.
    const int attribs[] = {OSMESA_FORMAT,
                           OSMESA_RGBA,
                           OSMESA_DEPTH_BITS,
                           0,
                           OSMESA_STENCIL_BITS,
                           0,
                           OSMESA_PROFILE,
                           OSMESA_COMPAT_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION,
                           3,
                           0};
    impl_->context = OSMesaCreateContextAttribs(attribs, nullptr);
    if (!impl_->context) throw std::runtime_error("MesaReference: OSMesaCreateContextAttribs failed");
    if (!OSMesaMakeCurrent(impl_->context, impl_->dummyBuffer.data(), GL_UNSIGNED_BYTE, 1, 1))
        throw std::runtime_error("MesaReference: OSMesaMakeCurrent failed");
    impl_->gl.load();
    const auto* r = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    impl_->renderer = r ? r : "?";
}

MesaReference::~MesaReference() = default;

const std::string& MesaReference::renderer() const noexcept { return impl_->renderer; }

std::string MesaReference::driver() const {
    const std::string& r = impl_->renderer;
    return r.substr(0, r.find(' '));
}

FormatCheck MesaReference::checkColorFormat(ColorFormat format) {
    TargetImage probe(4, 4, format, std::nullopt);
    std::ostringstream s;
    s << name(format) << ": ";
    const Impl::Framebuffer* fb = nullptr;
    try {
        fb = &impl_->framebufferFor(probe);
    } catch (const std::runtime_error& e) { // e.g. not colour-renderable: an incomplete framebuffer
        while (glGetError() != GL_NO_ERROR) {
        }
        s << "Mesa cannot render to it (" << e.what() << "): not compared";
        return {false, s.str()};
    }
    glBindTexture(GL_TEXTURE_2D, fb->color);
    static constexpr GLenum QUERIES[] = {GL_TEXTURE_RED_SIZE, GL_TEXTURE_GREEN_SIZE, GL_TEXTURE_BLUE_SIZE,
                                         GL_TEXTURE_ALPHA_SIZE, GL_TEXTURE_LUMINANCE_SIZE};
    std::array<GLint, 5> got{};
    for (std::size_t i = 0; i < got.size(); ++i) glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, QUERIES[i], &got[i]);
    checkGl("checkColorFormat");
    // Our L8 is GL's luminance (its bits reported as LUMINANCE_SIZE, none as R);
    // every other format must report exactly its R, G, B, A bits and no luminance.
    std::array<int, 5> want{};
    const auto bits = channelBits(format);
    std::copy(bits.begin(), bits.end(), want.begin());
    if (format == ColorFormat::L8) std::swap(want[0], want[4]);
    bool exact = true;
    for (std::size_t i = 0; i < want.size(); ++i) exact = exact && got[i] == want[i];
    s << "Mesa stores R" << got[0] << " G" << got[1] << " B" << got[2] << " A" << got[3];
    if (got[4]) s << " L" << got[4];
    s << (exact ? " (exact)" : " (not our bits: not compared)");
    return {exact, s.str()};
}

FormatCheck MesaReference::checkDepthFormat(rast::DepthFormat format) {
    TargetImage probe(4, 4, ColorFormat::RGBA8, format);
    const auto& fb = impl_->framebufferFor(probe);
    glBindTexture(GL_TEXTURE_2D, fb.depth);
    GLint depthBits = 0, stencilBits = 0, type = 0;
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_DEPTH_SIZE, &depthBits);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_STENCIL_SIZE, &stencilBits);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_DEPTH_TYPE, &type);
    checkGl("checkDepthFormat");
    const bool isFloat = format == rast::DepthFormat::D32F || format == rast::DepthFormat::D32FS8;
    const int wantDepth = format == rast::DepthFormat::D16 ? 16 : format == rast::DepthFormat::D24S8 ? 24 : 32;
    const int wantStencil = hasStencilBits(format) ? 8 : 0;
    const bool exact = depthBits == wantDepth && stencilBits == wantStencil &&
                       static_cast<GLenum>(type) == (isFloat ? GL_FLOAT : GL_UNSIGNED_NORMALIZED);
    std::ostringstream s;
    s << name(format) << ": Mesa stores D" << depthBits << (static_cast<GLenum>(type) == GL_FLOAT ? "F" : "")
      << " S" << stencilBits << (exact ? " (exact)" : " (not our bits: not compared)");
    return {exact, s.str()};
}

void MesaReference::render(TargetImage& target, std::span<const Operation> operations) {
    Impl& m = *impl_;
    m.makeCurrent();
    const auto& fb = m.framebufferFor(target);
    m.upload(target, fb);
    Impl::TextureCache textures;
    m.run(target, fb, operations, textures, true);
    m.readBack(target);
    for (auto& [tex, id] : textures) glDeleteTextures(1, &id);
    checkGl("render");
}

std::string MesaReference::version() const {
    impl_->makeCurrent();
    const auto* v = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    return v ? v : "?";
}

void MesaReference::beginFrames(const TargetImage& target, std::span<const Operation> operations) {
    Impl& m = *impl_;
    m.makeCurrent();
    m.endTimedFrames();
    Impl::TimedFrames t;
    t.target = &target;
    t.framebuffer = &m.framebufferFor(target);
    t.operations = operations;
    // One untimed frame: it checks every operation as render() does (indices
    // included), uploads every texture into the series' cache and lets llvmpipe
    // compile its code for these states. Then the target's own contents.
    try {
        m.run(target, *t.framebuffer, operations, t.textures, true);
        glFinish();
        m.upload(target, *t.framebuffer);
        checkGl("beginFrames");
    } catch (...) {
        for (auto& [tex, id] : t.textures) glDeleteTextures(1, &id);
        throw;
    }
    m.timed = std::move(t);
}

void MesaReference::drawFrame() {
    Impl& m = *impl_;
    if (!m.timed) throw std::logic_error("MesaReference::drawFrame(): no beginFrames()");
    m.makeCurrent();
    m.run(*m.timed->target, *m.timed->framebuffer, m.timed->operations, m.timed->textures, false);
    glFinish();
    checkGl("drawFrame");
}

void MesaReference::endFrames(TargetImage& target) {
    Impl& m = *impl_;
    if (!m.timed) throw std::logic_error("MesaReference::endFrames(): no beginFrames()");
    m.makeCurrent();
    m.gl.BindFramebuffer(GL_FRAMEBUFFER, m.timed->framebuffer->fbo);
    m.readBack(target);
    m.endTimedFrames();
    checkGl("endFrames");
}

} // namespace tessera::test::mesa
