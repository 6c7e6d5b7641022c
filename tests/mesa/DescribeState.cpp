// State as text (see DescribeState.h).
#include "mesa/DescribeState.h"

#include <sstream>

namespace tessera::test::mesa {

const char* name(rast::CompareFunc f) noexcept {
    static constexpr const char* N[] = {"NEVER", "LESS", "EQUAL", "LEQUAL", "GREATER", "NOTEQUAL", "GEQUAL", "ALWAYS"};
    return N[static_cast<int>(f)];
}

const char* name(rast::StencilOp op) noexcept {
    static constexpr const char* N[] = {"KEEP", "ZERO", "REPLACE", "INCR", "DECR", "INCR_WRAP", "DECR_WRAP", "INVERT"};
    return N[static_cast<int>(op)];
}

const char* name(rast::BlendFactor f) noexcept {
    static constexpr const char* N[] = {"ZERO",
                                        "ONE",
                                        "SRC_COLOR",
                                        "ONE_MINUS_SRC_COLOR",
                                        "DST_COLOR",
                                        "ONE_MINUS_DST_COLOR",
                                        "SRC_ALPHA",
                                        "ONE_MINUS_SRC_ALPHA",
                                        "DST_ALPHA",
                                        "ONE_MINUS_DST_ALPHA",
                                        "CONSTANT_COLOR",
                                        "ONE_MINUS_CONSTANT_COLOR",
                                        "CONSTANT_ALPHA",
                                        "ONE_MINUS_CONSTANT_ALPHA",
                                        "SRC_ALPHA_SATURATE"};
    return N[static_cast<int>(f)];
}

const char* name(rast::BlendEquation e) noexcept {
    static constexpr const char* N[] = {"ADD", "SUBTRACT", "REVERSE_SUBTRACT", "MIN", "MAX"};
    return N[static_cast<int>(e)];
}

const char* name(rast::LogicOp op) noexcept {
    static constexpr const char* N[] = {"CLEAR", "AND",   "AND_REVERSE", "COPY",          "AND_INVERTED", "NOOP",
                                        "XOR",   "OR",    "NOR",         "EQUIV",         "INVERT",       "OR_REVERSE",
                                        "COPY_INVERTED", "OR_INVERTED", "NAND", "SET"};
    return N[static_cast<int>(op)];
}

namespace {

void rgba(std::ostream& s, const std::array<float, 4>& c) {
    s << '(' << c[0] << ", " << c[1] << ", " << c[2] << ", " << c[3] << ')';
}

void rect(std::ostream& s, const std::array<int, 4>& r) {
    s << "x " << r[0] << ", y " << r[1] << ", " << r[2] << "×" << r[3];
}

void mask(std::ostream& s, const std::array<bool, 4>& m) {
    s << (m[0] ? 'R' : '-') << (m[1] ? 'G' : '-') << (m[2] ? 'B' : '-') << (m[3] ? 'A' : '-');
}

void rgb3(std::ostream& s, const std::array<float, 3>& v) { s << '(' << v[0] << ", " << v[1] << ", " << v[2] << ')'; }

const char* onOff(bool on) { return on ? "on" : "off"; }

bool isIdentity(const rast::Mat4& m) { return m == rast::IDENTITY; }

/// A column-major matrix, one row after the other.
void matrix(std::ostream& s, const std::string& indent, const char* what, const rast::Mat4& m) {
    s << indent << what << " (rows)";
    for (int r = 0; r < 4; ++r) {
        s << (r ? "; " : " ");
        for (int c = 0; c < 4; ++c) s << (c ? " " : "") << m[static_cast<std::size_t>(4 * c + r)];
    }
    s << '\n';
}

/// §2.12.1's state: the flags, the light model, the material and each light on.
void lighting(std::ostream& s, const rast::PipelineState& st, const rast::Uniforms& u, const std::string& indent) {
    s << indent << "lighting on, " << st.lightCount << " lights, two-sided " << onOff(st.twoSidedLighting)
      << ", local viewer " << onOff(st.localViewer) << ", colour material " << onOff(st.colorMaterial)
      << " (ambient and diffuse), normalize " << onOff(st.normalize) << ", rescale normal " << onOff(st.rescaleNormal)
      << (st.perPixelLighting ? ", per pixel" : "") << '\n';
    s << indent << "  light model ambient ";
    rgba(s, u.lightModelAmbient);
    s << "; current normal ";
    rgb3(s, u.normal);
    s << '\n';
    const rast::MaterialParams& m = u.material;
    s << indent << "  material ambient ";
    rgba(s, m.ambient);
    s << " diffuse ";
    rgba(s, m.diffuse);
    s << " specular ";
    rgba(s, m.specular);
    s << " emission ";
    rgba(s, m.emission);
    s << " shininess " << m.shininess << '\n';
    for (int i = 0; i < st.lightCount && i < rast::MAX_LIGHTS; ++i) {
        const rast::LightParams& l = u.lights[static_cast<std::size_t>(i)];
        s << indent << "  light " << i << (l.position[3] == 0.0f ? " directional" : l.spotCutoff != 180.0f ? " spot" : " point")
          << " position (eye) ";
        rgba(s, l.position);
        s << " ambient ";
        rgba(s, l.ambient);
        s << " diffuse ";
        rgba(s, l.diffuse);
        s << " specular ";
        rgba(s, l.specular);
        if (l.spotCutoff != 180.0f) {
            s << " spot direction ";
            rgb3(s, l.spotDirection);
            s << " exponent " << l.spotExponent << " cut-off " << l.spotCutoff;
        }
        if (l.position[3] != 0.0f)
            s << " attenuation " << l.constantAttenuation << ", " << l.linearAttenuation << ", "
              << l.quadraticAttenuation;
        s << '\n';
    }
}

} // namespace

std::string describe(const rast::PipelineState& st, const rast::Uniforms& u, const std::string& indent) {
    std::ostringstream s;
    s.precision(9);
    s << indent << "colour " ;
    rgba(s, u.color);
    s << ", shade " << (st.shadeModel == rast::ShadeModel::Flat ? "FLAT" : "SMOOTH") << ", front face "
      << (st.frontFace == rast::FrontFace::CCW ? "CCW" : "CW") << ", cull "
      << (st.cull == rast::CullMode::None ? "NONE" : st.cull == rast::CullMode::Back ? "BACK" : "FRONT") << '\n';
    if (!isIdentity(u.modelView)) matrix(s, indent, "model-view", u.modelView);
    if (!isIdentity(u.projection)) matrix(s, indent, "projection", u.projection);
    if (st.lighting) lighting(s, st, u, indent);
    if (st.fog != rast::FogMode::None) s << indent << "fog mode " << static_cast<int>(st.fog) << '\n';
    if (st.dither) s << indent << "dither on\n";
    if (st.sampleAlphaToCoverage || st.sampleAlphaToOne || st.sampleCoverage || !st.multisample)
        s << indent << "multisample " << (st.multisample ? "on" : "off") << ", alpha to coverage "
          << (st.sampleAlphaToCoverage ? "on" : "off") << ", alpha to one " << (st.sampleAlphaToOne ? "on" : "off")
          << ", sample coverage " << (st.sampleCoverage ? "on" : "off") << " value " << u.sampleCoverageValue
          << (u.sampleCoverageInvert ? " inverted" : "") << '\n';
    if (st.scissorTest) {
        s << indent << "scissor ";
        rect(s, u.scissor);
        s << '\n';
    }
    if (st.alphaFunc != rast::CompareFunc::Always)
        s << indent << "alpha test " << name(st.alphaFunc) << " ref " << u.alphaRef << '\n';
    if (st.stencil.enabled) {
        const rast::StencilFaceState* faces[2] = {&st.stencil.front, &st.stencil.back};
        for (int f = 0; f < 2; ++f) {
            const auto& v = u.stencil[static_cast<std::size_t>(f)];
            s << indent << "stencil " << (f == 0 ? "front" : "back ") << ' ' << name(faces[f]->func) << " ref " << v.ref
              << " value mask 0x" << std::hex << int(v.valueMask) << " write mask 0x" << int(v.writeMask) << std::dec
              << ", fail " << name(faces[f]->fail) << ", zfail " << name(faces[f]->depthFail) << ", zpass "
              << name(faces[f]->depthPass) << '\n';
        }
    }
    s << indent << "depth test " << (st.depthTest ? name(st.depthFunc) : "off") << ", write "
      << (st.depthWrite ? "on" : "off") << '\n';
    if (st.logicOpEnabled) {
        s << indent << "logic op " << name(st.logicOp) << (st.blend.enabled ? " (blending set but ignored)" : "") << '\n';
    } else if (st.blend.enabled) {
        const rast::BlendState& b = st.blend;
        s << indent << "blend colour " << name(b.colorEquation) << "(" << name(b.srcColor) << ", " << name(b.dstColor)
          << "), alpha " << name(b.alphaEquation) << "(" << name(b.srcAlpha) << ", " << name(b.dstAlpha)
          << "), constant ";
        rgba(s, u.blendColor);
        s << '\n';
    }
    s << indent << "colour mask ";
    mask(s, st.colorWriteMask);
    s << '\n';
    return s.str();
}

std::string describe(const rast::ClearParams& c) {
    std::ostringstream s;
    s.precision(9);
    s << "clear";
    if (c.color) {
        s << " colour ";
        rgba(s, c.colorValue);
        s << " mask ";
        mask(s, c.colorWriteMask);
    }
    if (c.depth) s << " depth " << c.depthValue;
    if (c.stencil) s << " stencil " << int(c.stencilValue);
    if (c.scissorTest) {
        s << " scissor ";
        rect(s, c.scissor);
    }
    if (c.dither) s << " dither";
    return s.str();
}

} // namespace tessera::test::mesa
