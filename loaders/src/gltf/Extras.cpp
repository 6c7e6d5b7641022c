// Extras: see Extras.h. The JSON is stored as text (nlohmann's compact dump) so
// the public API needs no JSON library; the raw document is read, as tinygltf's
// Value would lose the difference between integers and floats.
#include "Extras.h"

#include "JsonChecks.h"

#include <engine/Image2D.h>
#include <engine/Material.h>

namespace tessera::loaders::gltf {

namespace {

const json* extrasOf(const json& object) {
    if (!object.is_object()) return nullptr;
    return checks::member(object, "extras");
}

/// Extras of element `index` of root array `key` onto each of `targets`.
template <class T>
void onEach(const Context& ctx, const char* key, const std::vector<std::vector<T*>>& table) {
    const json& array = checks::root(ctx, key);
    for (std::size_t i = 0; i < table.size() && i < array.size(); ++i)
        for (T* t : table[i]) setExtras(*t, array[i]);
}

} // namespace

void setExtras(Object3D& target, const json& object) {
    if (const json* e = extrasOf(object)) target.setUserObject(GltfExtras{e->dump()});
}

void keepExtras(const Context& ctx, const SceneObjects& objects, ImportResult& result, int scene) {
    onEach(ctx, "nodes", objects.nodes);
    onEach(ctx, "meshes", objects.meshes);
    onEach(ctx, "cameras", objects.cameras);
    onEach(ctx, "materials", objects.appearances);
    onEach(ctx, "materials", objects.materials);
    // Materials are unnamed by the appearance builder: their material's name.
    const json& materials = checks::root(ctx, "materials");
    for (std::size_t i = 0; i < objects.materials.size() && i < materials.size(); ++i)
        if (const json* n = checks::member(materials[i], "name"); n && n->is_string())
            for (Material* m : objects.materials[i]) m->setName(n->get<std::string>());

    const json* ext = checks::member(ctx.doc, "extensions");
    const json* punctual = ext && ext->is_object() ? checks::member(*ext, "KHR_lights_punctual") : nullptr;
    const json* lights = punctual && punctual->is_object() ? checks::member(*punctual, "lights") : nullptr;
    if (lights && lights->is_array())
        for (std::size_t i = 0; i < objects.lights.size() && i < lights->size(); ++i)
            for (Light* l : objects.lights[i]) setExtras(*l, (*lights)[i]);

    const json& images = checks::root(ctx, "images");
    for (std::size_t i = 0; i < ctx.images.size() && i < images.size(); ++i) {
        if (!ctx.images[i]) continue;
        setExtras(*ctx.images[i], images[i]);
        if (const json* n = checks::member(images[i], "name"); n && n->is_string() && ctx.images[i]->getName().empty())
            ctx.images[i]->setName(n->get<std::string>());
    }
    const json& animations = checks::root(ctx, "animations");
    for (std::size_t i = 0; i < result.animations.size() && i < animations.size(); ++i)
        setExtras(*result.animations[i].controller, animations[i]);
    const json& scenes = checks::root(ctx, "scenes");
    if (scene >= 0 && std::size_t(scene) < scenes.size()) setExtras(*result.world, scenes[std::size_t(scene)]);
}

} // namespace tessera::loaders::gltf
