// Cameras and KHR_lights_punctual lights. Angles go to radians through
// preimage(), so that the importer's glm::degrees() of the written float gives
// back the engine's degrees exactly. An aspect ratio of 0 ("the viewport's")
// is glTF's missing aspectRatio. AMBIENT lights have no glTF type: they are
// written as directional lights whose TESSERA_m3g mode says AMBIENT.
#include "ExportState.h"

#include <glm/trigonometric.hpp>

#include <cmath>

namespace tessera::loaders::gltf::exporter {

namespace {

float toRadians(float degrees) {
    return preimage(degrees, glm::radians(degrees), [](float r) { return glm::degrees(r); });
}

} // namespace

int writeCamera(State& s, const Camera& camera) {
    const std::string who = describe(camera);
    json c = json::object();
    if (!camera.getName().empty()) c["name"] = camera.getName();
    switch (camera.getProjectionType()) {
    case Camera::PERSPECTIVE: {
        json p = {{"yfov", number(toRadians(camera.getFovy()), who + " fovy")},
                  {"znear", number(camera.getNear(), who + " near")}};
        if (camera.getAspectRatio() > 0.0f) p["aspectRatio"] = number(camera.getAspectRatio(), who + " aspect");
        if (std::isfinite(camera.getFar())) p["zfar"] = number(camera.getFar(), who + " far");
        c["type"] = "perspective";
        c["perspective"] = std::move(p);
        break;
    }
    case Camera::PARALLEL: {
        // The importer: height = 2·|ymag|, aspect = |xmag / ymag|. glTF needs an
        // xmag, so an aspect of 0 (the viewport's) is written as 1.
        const float ymag = camera.getFovy() / 2.0f;
        const float aspect = camera.getAspectRatio() > 0.0f ? camera.getAspectRatio() : 1.0f;
        const float xmag = preimage(aspect, aspect * ymag, [ymag](float x) { return std::fabs(x / ymag); });
        c["type"] = "orthographic";
        c["orthographic"] = {{"xmag", number(xmag, who + " width")},
                             {"ymag", number(ymag, who + " height")},
                             {"znear", number(camera.getNear(), who + " near")},
                             {"zfar", number(camera.getFar(), who + " far")}};
        break;
    }
    default: s.fail(who + ": a GENERIC projection cannot be written to glTF");
    }
    return s.appendUnique("cameras", std::move(c));
}

int writeLight(State& s, const Light& light) {
    const std::string who = describe(light);
    json l = json::object();
    if (!light.getName().empty()) l["name"] = light.getName();
    const glm::vec3& color = light.getColor();
    l["color"] = numbers(std::span<const float>(&color[0], 3), who + " colour");
    l["intensity"] = number(light.getIntensity(), who + " intensity");
    switch (light.getMode()) {
    case Light::OMNI: l["type"] = "point"; break;
    case Light::SPOT:
        l["type"] = "spot";
        l["spot"] = {{"innerConeAngle", 0}, {"outerConeAngle", number(toRadians(light.getSpotAngle()), who)}};
        break;
    default: l["type"] = "directional"; break; // DIRECTIONAL, and AMBIENT (the extension says so)
    }
    if (json e = m3gLightOrNull(light); !e.is_null()) {
        l["extensions"]["TESSERA_m3g"] = std::move(e);
        s.extensionsUsed.insert("TESSERA_m3g");
    }
    json& lights = s.doc["extensions"]["KHR_lights_punctual"]["lights"];
    if (!lights.is_array()) lights = json::array();
    lights.push_back(std::move(l));
    return int(lights.size()) - 1;
}

} // namespace tessera::loaders::gltf::exporter
