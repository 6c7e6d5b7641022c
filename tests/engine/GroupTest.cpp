// Group: the tree rules of M3G (one parent, no cycles) and find().
#include <engine/Group.h>
#include <engine/World.h>

#include <catch2/catch.hpp>

using namespace tessera;

TEST_CASE("Group: children keep their order and parent", "[engine][group]") {
    auto g = std::make_shared<Group>();
    auto a = std::make_shared<Group>(), b = std::make_shared<Group>();
    g->addChild(a);
    g->addChild(b);
    REQUIRE(g->getChildCount() == 2);
    REQUIRE(g->getChild(0) == a.get());
    REQUIRE(g->getChild(1) == b.get());
    REQUIRE(a->getParent() == g.get());
    g->removeChild(a.get());
    REQUIRE(g->getChildCount() == 1);
    REQUIRE(a->getParent() == nullptr);
}

TEST_CASE("Group: a node has one parent and no cycles", "[engine][group]") {
    auto g = std::make_shared<Group>(), h = std::make_shared<Group>(), c = std::make_shared<Group>();
    g->addChild(h);
    h->addChild(c);
    REQUIRE_THROWS_WITH(h->addChild(g), "Group::addChild(): the node is an ancestor of this group");
    REQUIRE_THROWS_WITH(g->addChild(c), "Group::addChild(): the node already has another parent");
    REQUIRE_THROWS_WITH(g->addChild(g), "Group::addChild(): a group cannot be its own child");
    REQUIRE_THROWS_WITH(g->addChild(nullptr), "Group::addChild(): child is null");
    REQUIRE_THROWS_WITH(g->getChild(3), "Group::getChild(): index 3 out of range [0, 1)");
}

TEST_CASE("Group: destroying a group detaches its children", "[engine][group]") {
    auto child = std::make_shared<Group>();
    {
        auto g = std::make_shared<Group>();
        g->addChild(child);
        REQUIRE(child->getParent() == g.get());
    }
    REQUIRE(child->getParent() == nullptr);
}

TEST_CASE("Object3D: find by user ID, depth first", "[engine][group]") {
    auto w = std::make_shared<World>();
    auto a = std::make_shared<Group>(), b = std::make_shared<Group>();
    w->addChild(a);
    a->addChild(b);
    b->setUserID(42);
    REQUIRE(w->find(42) == b.get());
    REQUIRE(w->find(7) == nullptr);
}
