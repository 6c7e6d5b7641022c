// StoredPose: see StoredPose.h. Each captured property is restored through the
// class's public setter with the value its getter gave at capture time; camera
// planes and field of view through setPerspective()/setParallel() with all four
// stored parameters (GENERIC cameras are not animated by the engine).
#include "StoredPose.h"

#include <engine/AnimationTrack.h>
#include <engine/Camera.h>
#include <engine/Light.h>
#include <engine/Material.h>
#include <engine/MorphingMesh.h>

#include <set>
#include <unordered_set>

namespace tessera::loaders {

namespace {

using P = AnimationTrack::Property;

/// A restorer for `property` of `o`, or an empty function when not captured.
std::function<void()> restorer(Object3D& o, int property) {
    const std::weak_ptr<Object3D> weak = o.weak_from_this();
    // `f(T&)` on the object when it still exists.
    auto on = [weak]<class T>(std::function<void(T&)> f) -> std::function<void()> {
        return [weak, f]() {
            if (auto obj = weak.lock())
                if (auto* t = dynamic_cast<T*>(obj.get())) f(*t);
        };
    };
    if (auto* m = dynamic_cast<Material*>(&o)) {
        if (property == P::SHININESS)
            return on(std::function<void(Material&)>([v = m->getShininess()](Material& x) { x.setShininess(v); }));
        const Material::Target target = property == P::AMBIENT_COLOR    ? Material::AMBIENT
                                        : property == P::EMISSIVE_COLOR  ? Material::EMISSIVE
                                        : property == P::SPECULAR_COLOR  ? Material::SPECULAR
                                                                         : Material::DIFFUSE; // and ALPHA
        return on(std::function<void(Material&)>(
            [target, v = m->getColor(target)](Material& x) { x.setColor(target, v); }));
    }
    if (auto* mm = dynamic_cast<MorphingMesh*>(&o); mm && property == P::MORPH_WEIGHTS)
        return on(std::function<void(MorphingMesh&)>([v = mm->getWeights()](MorphingMesh& x) { x.setWeights(v); }));
    if (auto* c = dynamic_cast<Camera*>(&o);
        c && (property == P::FIELD_OF_VIEW || property == P::NEAR_DISTANCE || property == P::FAR_DISTANCE)) {
        const Camera::Projection type = c->getProjectionType();
        if (type == Camera::GENERIC) return {};
        return on(std::function<void(Camera&)>(
            [type, fovy = c->getFovy(), aspect = c->getAspectRatio(), near = c->getNear(), far = c->getFar()](Camera& x) {
                if (type == Camera::PERSPECTIVE) x.setPerspective(fovy, aspect, near, far);
                else x.setParallel(fovy, aspect, near, far);
            }));
    }
    if (auto* l = dynamic_cast<Light*>(&o)) {
        switch (property) {
        case P::COLOR: return on(std::function<void(Light&)>([v = l->getColor()](Light& x) { x.setColor(v); }));
        case P::INTENSITY:
            return on(std::function<void(Light&)>([v = l->getIntensity()](Light& x) { x.setIntensity(v); }));
        case P::SPOT_ANGLE:
            return on(std::function<void(Light&)>([v = l->getSpotAngle()](Light& x) { x.setSpotAngle(v); }));
        case P::SPOT_EXPONENT:
            return on(std::function<void(Light&)>([v = l->getSpotExponent()](Light& x) { x.setSpotExponent(v); }));
        default: break;
        }
    }
    if (auto* n = dynamic_cast<Node*>(&o)) {
        switch (property) {
        case P::VISIBILITY:
            return on(std::function<void(Node&)>([v = n->isRenderingEnabled()](Node& x) { x.setRenderingEnable(v); }));
        case P::PICKABILITY:
            return on(std::function<void(Node&)>([v = n->isPickingEnabled()](Node& x) { x.setPickingEnable(v); }));
        case P::ALPHA:
            return on(std::function<void(Node&)>([v = n->getAlphaFactor()](Node& x) { x.setAlphaFactor(v); }));
        default: break;
        }
    }
    if (auto* t = dynamic_cast<Transformable*>(&o)) {
        switch (property) {
        case P::TRANSLATION:
            return on(std::function<void(Transformable&)>(
                [v = t->getTranslation()](Transformable& x) { x.setTranslation(v); }));
        case P::ORIENTATION:
            return on(std::function<void(Transformable&)>(
                [v = t->getOrientationQuat()](Transformable& x) { x.setOrientation(v); }));
        case P::SCALE:
            return on(std::function<void(Transformable&)>([v = t->getScale()](Transformable& x) { x.setScale(v); }));
        default: break;
        }
    }
    return {};
}

void visit(Object3D* o, std::unordered_set<Object3D*>& seen, StoredPose& pose) {
    if (!o || !seen.insert(o).second) return;
    std::set<int> properties;
    for (int i = 0; i < o->getAnimationTrackCount(); ++i) properties.insert(o->getAnimationTrack(i)->getTargetProperty());
    for (int p : properties)
        if (auto r = restorer(*o, p)) pose.restorers.push_back(std::move(r));
    for (Object3D* r : o->getReferences()) visit(r, seen, pose);
}

} // namespace

std::shared_ptr<StoredPose> StoredPose::capture(Object3D& root) {
    auto pose = std::make_shared<StoredPose>();
    std::unordered_set<Object3D*> seen;
    visit(&root, seen, *pose);
    return pose;
}

void StoredPose::restore() const {
    for (const auto& r : restorers) r();
}

} // namespace tessera::loaders
