// GltfM3gErrors: the strict schema of TESSERA_m3g (and KHR_node_visibility).
// Each row spoils one field of a valid file (M3gTestScene.h's quad) and expects
// an ImportError of the given kind naming the exact JSON path and problem.
#include "M3gTestScene.h"

#include <functional>

using namespace m3g_test;
using Kind = tessera::loaders::ImportError::Kind;

namespace {

struct Row {
    const char* name;
    std::function<void(json&)> spoil;
    Kind kind;
    const char* path;
    const char* problem;
};

json& mat(json& d) { return ext(d["materials"][0]); }

void addFaces(json& d) {
    d["images"] = json::array();
    for (int i = 0; i < 6; ++i) d["images"].push_back({{"uri", "quad.bin"}}); // never decoded: validation fails first
}

} // namespace

TEST_CASE("GltfM3gErrors: each spoiled field names its JSON path", "[loaders][gltf][m3g][errors]") {
    // clang-format off
    const Row rows[] = {
        {"unknown field", [](json& d) { mat(d)["colour"] = 1; }, Kind::Malformed,
         "/materials/0/extensions/TESSERA_m3g/colour", "unknown field 'colour'"},
        {"stencil func name", [](json& d) { mat(d)["compositingMode"]["stencil"]["front"]["func"] = "SOMETIMES"; },
         Kind::Malformed, "/materials/0/extensions/TESSERA_m3g/compositingMode/stencil/front/func",
         "unknown value 'SOMETIMES' (expected one of NEVER, LESS, EQUAL, LEQUAL, GREATER, NOTEQUAL, GEQUAL, ALWAYS)"},
        {"stencil ref range", [](json& d) { mat(d)["compositingMode"]["stencil"]["back"]["ref"] = 256; },
         Kind::Malformed, "/materials/0/extensions/TESSERA_m3g/compositingMode/stencil/back/ref",
         "value 256 is out of range [0, 255]"},
        {"unknown stencil field", [](json& d) { mat(d)["compositingMode"]["stencil"]["side"] = json::object(); },
         Kind::Malformed, "/materials/0/extensions/TESSERA_m3g/compositingMode/stencil/side", "unknown field 'side'"},
        {"depthWrite type", [](json& d) { mat(d)["compositingMode"]["depthWrite"] = 1; }, Kind::Malformed,
         "/materials/0/extensions/TESSERA_m3g/compositingMode/depthWrite", "must be a boolean"},
        {"blending preset", [](json& d) { mat(d)["compositingMode"]["blending"] = "ALPHA_DARKEN"; }, Kind::Malformed,
         "/materials/0/extensions/TESSERA_m3g/compositingMode/blending",
         "unknown value 'ALPHA_DARKEN' (expected one of REPLACE, ALPHA, ALPHA_ADD, MODULATE, MODULATE_X2, ADD, ALPHA_PREMULTIPLIED)"},
        {"saturate as destination", [](json& d) { mat(d)["compositingMode"]["blender"]["dstColor"] = "SRC_ALPHA_SATURATE"; },
         Kind::Malformed, "/materials/0/extensions/TESSERA_m3g/compositingMode/blender/dstColor",
         "SRC_ALPHA_SATURATE is a source factor only"},
        {"scissor width", [](json& d) { mat(d)["compositingMode"]["scissor"] = {0, 0, -1, 4}; }, Kind::Malformed,
         "/materials/0/extensions/TESSERA_m3g/compositingMode/scissor/2", "value -1 is out of range [0, 2147483647]"},
        {"alpha test function name", [](json& d) { mat(d)["compositingMode"]["alphaTest"] = {{"func", "less"}, {"ref", 0.5}}; },
         Kind::Malformed, "/materials/0/extensions/TESSERA_m3g/compositingMode/alphaTest/func",
         "unknown value 'less' (expected one of NEVER, LESS, EQUAL, LEQUAL, GREATER, NOTEQUAL, GEQUAL, ALWAYS)"},
        {"alpha test ref range", [](json& d) { mat(d)["compositingMode"]["alphaTest"] = {{"func", "LESS"}, {"ref", 1.5}}; },
         Kind::Malformed, "/materials/0/extensions/TESSERA_m3g/compositingMode/alphaTest/ref",
         "value 1.5 is out of range [0, 1]"},
        {"colour write mask element", [](json& d) { mat(d)["compositingMode"]["colorWriteMask"] = {true, 0, true, true}; },
         Kind::Malformed, "/materials/0/extensions/TESSERA_m3g/compositingMode/colorWriteMask/1", "must be a boolean"},
        {"colour write mask length", [](json& d) { mat(d)["compositingMode"]["colorWriteMask"] = {true, false, true}; },
         Kind::Malformed, "/materials/0/extensions/TESSERA_m3g/compositingMode/colorWriteMask",
         "must be an array of 4 booleans"},
        {"diffuse length", [](json& d) { mat(d)["lighting"]["diffuse"] = {1, 1, 1}; }, Kind::Malformed,
         "/materials/0/extensions/TESSERA_m3g/lighting/diffuse", "must be an array of 4 numbers"},
        {"shininess range", [](json& d) { mat(d)["lighting"]["shininess"] = 129; }, Kind::Malformed,
         "/materials/0/extensions/TESSERA_m3g/lighting/shininess", "value 129 is out of range [0, 128]"},
        {"layer range", [](json& d) { mat(d)["layer"] = 64; }, Kind::Malformed,
         "/materials/0/extensions/TESSERA_m3g/layer", "value 64 is out of range [-63, 63]"},
        {"culling name", [](json& d) { mat(d)["polygonMode"]["culling"] = "back"; }, Kind::Malformed,
         "/materials/0/extensions/TESSERA_m3g/polygonMode/culling",
         "unknown value 'back' (expected one of BACK, FRONT, NONE)"},
        {"fog mode", [](json& d) { mat(d)["fog"]["mode"] = "EXPONENTIAL"; }, Kind::Malformed,
         "/materials/0/extensions/TESSERA_m3g/fog/mode", "unknown value 'EXPONENTIAL' (expected one of LINEAR, EXP, EXP2)"},
        {"fog density", [](json& d) { mat(d)["fog"]["density"] = -0.5; }, Kind::Malformed,
         "/materials/0/extensions/TESSERA_m3g/fog/density", "value -0.5 is out of range [0, ∞]"},
        {"texture index", [](json& d) { mat(d)["textures"] = {{{"texture", {{"index", 0}}}}}; }, Kind::Malformed,
         "/materials/0/extensions/TESSERA_m3g/textures/0/texture/index", "texture 0 does not exist (the file has 0)"},
        {"unit source", [](json& d) { mat(d)["textures"] = {{{"function", "ADD"}}}; }, Kind::Malformed,
         "/materials/0/extensions/TESSERA_m3g/textures/0", "a texture unit needs exactly one of 'texture' and 'cubeMap'"},
        {"cube map index", [](json& d) { mat(d)["textures"] = {{{"cubeMap", 0}}}; }, Kind::Malformed,
         "/materials/0/extensions/TESSERA_m3g/textures/0/cubeMap", "cube map 0 does not exist (the file has 0)"},
        {"too many units", [](json& d) { mat(d)["textures"] = json::array({1, 2, 3, 4, 5, 6, 7, 8, 9}); }, Kind::Malformed,
         "/materials/0/extensions/TESSERA_m3g/textures", "has 9 units, more than the 4 texture units"},
        {"combine scale", [](json& d) { addFaces(d); ext(d)["cubeMaps"] = {{{"faces", {0, 1, 2, 3, 4, 5}}}};
             mat(d)["textures"] = {{{"cubeMap", 0}, {"function", {{"combine", {{"rgb", {{"scale", 3}}}}}}}}}; },
         Kind::Malformed, "/materials/0/extensions/TESSERA_m3g/textures/0/function/combine/rgb/scale", "must be 1, 2 or 4"},
        {"alpha DOT3", [](json& d) { addFaces(d); ext(d)["cubeMaps"] = {{{"faces", {0, 1, 2, 3, 4, 5}}}};
             mat(d)["textures"] = {{{"cubeMap", 0}, {"function", {{"combine", {{"alpha", {{"function", "DOT3_RGB"}}}}}}}}}; },
         Kind::Malformed, "/materials/0/extensions/TESSERA_m3g/textures/0/function/combine/alpha/function",
         "DOT3 functions combine colours only, not alpha"},
        {"matrix length", [](json& d) { addFaces(d); ext(d)["cubeMaps"] = {{{"faces", {0, 1, 2, 3, 4, 5}}}};
             mat(d)["textures"] = {{{"cubeMap", 0}, {"matrix", {1, 0, 0, 1}}}}; },
         Kind::Malformed, "/materials/0/extensions/TESSERA_m3g/textures/0/matrix", "must be an array of 16 numbers"},
        {"projector without camera", [](json& d) { addFaces(d); ext(d)["cubeMaps"] = {{{"faces", {0, 1, 2, 3, 4, 5}}}};
             mat(d)["textures"] = {{{"cubeMap", 0}, {"projector", {{"node", 0}}}}}; },
         Kind::Malformed, "/materials/0/extensions/TESSERA_m3g/textures/0/projector/node", "node 0 has no camera"},
        {"bumpLight without light", [](json& d) { addFaces(d); ext(d)["cubeMaps"] = {{{"faces", {0, 1, 2, 3, 4, 5}}}};
             mat(d)["textures"] = {{{"cubeMap", 0}, {"bumpLight", {{"node", 1}}}}}; },
         Kind::Malformed, "/materials/0/extensions/TESSERA_m3g/textures/0/bumpLight/node",
         "node 1 has no KHR_lights_punctual light"},
        {"unit format", [](json& d) { addFaces(d); ext(d)["cubeMaps"] = {{{"faces", {0, 1, 2, 3, 4, 5}}}};
             mat(d)["textures"] = {{{"cubeMap", 0}, {"format", "BGR"}}}; },
         Kind::Malformed, "/materials/0/extensions/TESSERA_m3g/textures/0/format",
         "unknown value 'BGR' (expected one of ALPHA, LUMINANCE, LUMINANCE_ALPHA, RGB, RGBA)"},
        {"cube face image", [](json& d) { addFaces(d); ext(d)["cubeMaps"] = {{{"faces", {0, 1, 2, 3, 4, 6}}}}; },
         Kind::Malformed, "/extensions/TESSERA_m3g/cubeMaps/0/faces/5", "image 6 does not exist (the file has 6)"},
        {"cube face count", [](json& d) { addFaces(d); ext(d)["cubeMaps"] = {{{"faces", {0, 1, 2}}}}; },
         Kind::Malformed, "/extensions/TESSERA_m3g/cubeMaps/0/faces",
         "must be an array of 6 image indices (+X, −X, +Y, −Y, +Z, −Z)"},
        {"render node", [](json& d) { ext(d)["cubeMaps"] = {{{"render", {{"node", 9}, {"size", 64}}}}}; },
         Kind::Malformed, "/extensions/TESSERA_m3g/cubeMaps/0/render/node", "node 9 does not exist (the file has 2)"},
        {"active camera", [](json& d) { ext(d["scenes"][0])["activeCamera"] = 0; }, Kind::Malformed,
         "/scenes/0/extensions/TESSERA_m3g/activeCamera", "node 0 has no camera"},
        {"background image", [](json& d) { ext(d["scenes"][0])["background"]["image"] = 0; }, Kind::Malformed,
         "/scenes/0/extensions/TESSERA_m3g/background/image", "image 0 does not exist (the file has 0)"},
        {"background image mode", [](json& d) { ext(d["scenes"][0])["background"]["imageMode"] = {"BORDER", "CLAMP"}; },
         Kind::Malformed, "/scenes/0/extensions/TESSERA_m3g/background/imageMode/1",
         "unknown value 'CLAMP' (expected one of BORDER, REPEAT)"},
        {"background colour range", [](json& d) { ext(d["scenes"][0])["background"]["color"] = {0, 0, 2, 1}; },
         Kind::Malformed, "/scenes/0/extensions/TESSERA_m3g/background/color/2", "value 2 is out of range [0, 1]"},
        {"node alpha factor", [](json& d) { ext(d["nodes"][0])["alphaFactor"] = 1.5; }, Kind::Malformed,
         "/nodes/0/extensions/TESSERA_m3g/alphaFactor", "value 1.5 is out of range [0, 1]"},
        {"node scope type", [](json& d) { ext(d["nodes"][1])["scope"] = "all"; }, Kind::Malformed,
         "/nodes/1/extensions/TESSERA_m3g/scope", "must be an integer"},
        {"light mode", [](json& d) {
             d["extensions"]["KHR_lights_punctual"]["lights"] = {{{"type", "point"}, {"extensions", {{"TESSERA_m3g", {{"mode", "POINT"}}}}}}}; },
         Kind::Malformed, "/extensions/KHR_lights_punctual/lights/0/extensions/TESSERA_m3g/mode",
         "unknown value 'POINT' (expected one of AMBIENT, DIRECTIONAL, OMNI, SPOT)"},
        {"light attenuation", [](json& d) {
             d["extensions"]["KHR_lights_punctual"]["lights"] = {{{"type", "point"}, {"extensions", {{"TESSERA_m3g", {{"attenuation", {0, 0, 0}}}}}}}}; },
         Kind::Malformed, "/extensions/KHR_lights_punctual/lights/0/extensions/TESSERA_m3g/attenuation",
         "the attenuation terms are all zero"},
        {"root unknown field", [](json& d) { ext(d)["textures"] = json::array(); }, Kind::Malformed,
         "/extensions/TESSERA_m3g/textures", "unknown field 'textures'"},
        {"node visibility type", [](json& d) { d["nodes"][0]["extensions"]["KHR_node_visibility"] = {{"visible", 0}}; },
         Kind::Malformed, "/nodes/0/extensions/KHR_node_visibility/visible", "must be a boolean"},
    };
    // clang-format on
    for (const Row& row : rows) {
        INFO(row.name);
        json doc = quad();
        doc["extensionsRequired"] = {"TESSERA_m3g"};
        row.spoil(doc);
        const auto file = write(doc, std::string("error_") + row.name);
        try {
            tessera::loaders::importGltf(file);
            FAIL("no ImportError");
        } catch (const tessera::loaders::ImportError& e) {
            CHECK(e.kind() == row.kind);
            CHECK(e.jsonPath() == row.path);
            CHECK(e.problem() == row.problem);
        }
    }
}

TEST_CASE("GltfM3gErrors: TESSERA_m3g and KHR_node_visibility are supported required extensions",
          "[loaders][gltf][m3g][errors]") {
    json doc = quad();
    doc["extensionsRequired"] = {"TESSERA_m3g", "KHR_node_visibility"};
    ext(doc["nodes"][0]) = {{"renderingEnabled", true}};
    auto r = load(doc, "required_ok");
    CHECK(r.diagnostics.warnings.empty());
}

TEST_CASE("GltfM3gErrors: a projector node outside the imported scene", "[loaders][gltf][m3g][errors]") {
    json doc = quad();
    const int t = addImage(doc, "p1x1", tessera::Image2D::RGB, 1, 1, {1, 2, 3});
    doc["nodes"].push_back({{"camera", 0}}); // node 2: in no scene
    ext(doc["materials"][0])["textures"] = {{{"texture", {{"index", t}}}, {"projector", {{"node", 2}}}}};
    try {
        load(doc, "projector_outside");
        FAIL("no ImportError");
    } catch (const tessera::loaders::ImportError& e) {
        CHECK(e.kind() == Kind::Malformed);
        CHECK(e.jsonPath() == "/materials/0/extensions/TESSERA_m3g/textures/0/projector/node");
        CHECK(e.problem() == "node 2 is not in the imported scene");
    }
}

TEST_CASE("GltfM3gErrors: cube-map faces must be square and alike", "[loaders][gltf][m3g][errors]") {
    json doc = quad();
    json faces = json::array();
    for (int f = 0; f < 6; ++f)
        faces.push_back(addImage(doc, "cubeface" + std::to_string(f), tessera::Image2D::RGB, f == 4 ? 4 : 2, 2,
                                 std::vector<std::uint8_t>(f == 4 ? 24 : 12, 7)));
    ext(doc)["cubeMaps"] = {{{"faces", faces}}};
    ext(doc["materials"][0])["textures"] = {{{"cubeMap", 0}}};
    try {
        load(doc, "cube_not_square");
        FAIL("no ImportError");
    } catch (const tessera::loaders::ImportError& e) {
        CHECK(e.kind() == Kind::Malformed);
        CHECK(e.jsonPath() == "/extensions/TESSERA_m3g/cubeMaps/0/faces/4");
        CHECK(e.problem() == "image 4 is 4x2, a cube face must be square");
    }
}
