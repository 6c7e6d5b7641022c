// UserObject: Object3D::setUserObject() / getUserObject(), M3G 1.1's slot for an
// application's own data: empty by default, kept as given, copied by
// duplicate() (a Group's descendants too) independently of the original, and
// not a change that makes caches rebuild (revision() stays).
#include <engine/Group.h>
#include <engine/Material.h>
#include <engine/Mesh.h>

#include <catch2/catch.hpp>

#include <any>
#include <memory>
#include <string>

using namespace tessera;

TEST_CASE("UserObject: empty by default, kept as given, cleared by an empty any", "[engine][userobject]") {
    auto m = std::make_shared<Material>();
    REQUIRE_FALSE(m->getUserObject().has_value());
    const unsigned revision = m->revision();
    m->setUserObject(std::string("{\"a\":1}"));
    const auto* s = std::any_cast<std::string>(&m->getUserObject());
    REQUIRE(s);
    CHECK(*s == "{\"a\":1}");
    CHECK(std::any_cast<int>(&m->getUserObject()) == nullptr); // holds a string, not an int
    CHECK(m->revision() == revision);                          // not a rendering change
    m->setUserObject(42);
    CHECK(std::any_cast<int>(m->getUserObject()) == 42);
    m->setUserObject(std::any());
    CHECK_FALSE(m->getUserObject().has_value());
}

TEST_CASE("UserObject: duplicate() copies it, for the node and its descendants", "[engine][userobject][duplicate]") {
    auto root = std::make_shared<Group>();
    auto child = std::make_shared<Group>();
    root->addChild(child);
    root->setUserObject(std::string("root"));
    child->setUserObject(7);
    auto shared = std::make_shared<int>(5);
    auto leaf = std::make_shared<Group>();
    child->addChild(leaf);
    leaf->setUserObject(shared);

    const Ref<Group> copy = duplicate(*root);
    REQUIRE(copy->getChildCount() == 1);
    auto* copiedChild = dynamic_cast<Group*>(copy->getChild(0));
    REQUIRE(copiedChild);
    REQUIRE(copiedChild != child.get());
    CHECK(std::any_cast<std::string>(copy->getUserObject()) == "root");
    CHECK(std::any_cast<int>(copiedChild->getUserObject()) == 7);
    // By value: a shared_ptr inside is shared, the any itself is not.
    auto* copiedLeaf = dynamic_cast<Group*>(copiedChild->getChild(0));
    REQUIRE(copiedLeaf);
    CHECK(std::any_cast<std::shared_ptr<int>>(copiedLeaf->getUserObject()) == shared);

    copy->setUserObject(std::string("changed"));
    CHECK(std::any_cast<std::string>(root->getUserObject()) == "root");
}
