#define BOOST_TEST_MODULE SensorsCollision
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <limits>

#include "hire/sim/CollisionMonitor.h"
#include "hire/sim/World.h"

using namespace hire;
using namespace hire::sim;

namespace
{
    const Vec3 kHalf(0.25, 0.25, 0.15);  // paper Table I collision box 0.5 x 0.5 x 0.3

    OrientedBox wall(const Vec3 &c, const Vec3 &size)
    {
        OrientedBox b;
        b.center = c;
        b.size = size;
        return b;
    }
}  // namespace

BOOST_AUTO_TEST_CASE(a_crash_into_a_box_counts_once_per_entry)
{
    World w;
    w.boxes = {wall(Vec3(3, 0, 1), Vec3(0.4, 4, 2)), wall(Vec3(5.5, 0, 1), Vec3(0.4, 4, 2))};
    CollisionMonitor m;
    // Fly straight through both walls and back: four entries, however long each one lasts.
    for (int i = 0; i <= 700; ++i)
    {
        m.check(w, 0.01 * i, Vec3(0.01 * i, 0, 1), kHalf);
        const double x = 0.01 * i;
        const bool inside =
            (x > 2.55 + 1e-9 && x < 3.45 - 1e-9) || (x > 5.05 + 1e-9 && x < 5.95 - 1e-9);
        const bool outside =
            (x < 2.55 - 1e-9) || (x > 3.45 + 1e-9 && x < 5.05 - 1e-9) || x > 5.95 + 1e-9;
        if (inside)
            BOOST_TEST_REQUIRE(m.inStaticCollision());
        if (outside)
            BOOST_TEST_REQUIRE(!m.inStaticCollision());
    }
    BOOST_TEST(m.staticCollisions() == 2);
    for (int i = 700; i >= 0; --i)
        m.check(w, 7 + 0.01 * (700 - i), Vec3(0.01 * i, 0, 1), kHalf);
    BOOST_TEST(m.staticCollisions() == 4);
    BOOST_TEST(m.dynamicCollisions() == 0);
    BOOST_TEST(m.minClearanceStatic() == 0.0);
    BOOST_TEST(m.checks() == 1402);
    // Sinking into the floor is a static collision as well.
    m.check(w, 20, Vec3(0, 0, 0.1), kHalf);
    BOOST_TEST(m.staticCollisions() == 5);
    BOOST_TEST(m.inCollision());
}

BOOST_AUTO_TEST_CASE(a_person_walking_through_the_robot_counts_once)
{
    World w;
    Person p;
    p.waypoints = {Vec3(2, -3, 0), Vec3(2, 3, 0)};
    p.speed = 0.5;
    w.people = {p};
    CollisionMonitor m;
    int stepsInside = 0;
    for (int i = 0; i <= 1200; ++i)  // 12 s: one crossing (the return comes at t = 18 s)
    {
        m.check(w, 0.01 * i, Vec3(2, 0, 1), kHalf);
        stepsInside += m.inDynamicCollision();
    }
    BOOST_TEST(m.dynamicCollisions() == 1);
    BOOST_TEST(m.staticCollisions() == 0);
    BOOST_TEST(m.minClearanceDynamic() == 0.0);
    // Overlap while |y_person| < 0.5: 1 m at 0.5 m/s = 2 s = about 200 steps.
    BOOST_TEST(std::abs(stepsInside - 199) <= 2);
    BOOST_TEST(m.minClearanceStatic() == 0.85, boost::test_tools::tolerance(1e-12));  // floor
}

BOOST_AUTO_TEST_CASE(clearances_are_exact)
{
    World w;
    w.boxes = {wall(Vec3(1.625, 0, 1), Vec3(0.75, 1, 1))};  // x in [1.25, 2]
    Person p;
    p.waypoints = {Vec3(3, 0, 0)};  // box x in [2.75, 3.25], z in [0, 1.8]
    w.people = {p};
    CollisionMonitor m;
    m.check(w, 0, Vec3(0, 0, 1), kHalf);
    BOOST_TEST(m.clearanceStatic() == 0.85, boost::test_tools::tolerance(1e-12));  // floor first
    BOOST_TEST(m.clearanceDynamic() == 2.5, boost::test_tools::tolerance(1e-12));
    w.floor = false;                           // (the scene follows the change)
    m.check(w, 0.1, Vec3(0, 3, 2.15), kHalf);  // above the person's head level, to the side
    // Box gaps to the wall: x 1.0, y 2.25, z 0.5.
    BOOST_TEST(m.clearanceStatic() == std::sqrt(1.0 + 2.25 * 2.25 + 0.25),
               boost::test_tools::tolerance(1e-12));
    BOOST_TEST(m.clearanceDynamic() == std::hypot(2.5, 2.5, 0.2),
               boost::test_tools::tolerance(1e-12));
    BOOST_TEST(m.minClearanceStatic() == 0.85, boost::test_tools::tolerance(1e-12));
    BOOST_TEST(m.minClearanceDynamic() == 2.5, boost::test_tools::tolerance(1e-12));
    BOOST_TEST(!m.inCollision());

    // Nothing within the horizon, nobody around: infinite clearances.
    World empty;
    empty.floor = false;
    CollisionMonitorParams hp;
    hp.staticClearanceHorizon = 1.0;
    CollisionMonitor far(hp);
    far.check(empty, 0, Vec3(0, 0, 1), kHalf);
    BOOST_TEST(std::isinf(far.minClearanceStatic()));
    BOOST_TEST(std::isinf(far.minClearanceDynamic()));

    far.reset();
    BOOST_TEST(far.checks() == 0);
}

BOOST_AUTO_TEST_CASE(bad_input_throws_and_leaves_counters)
{
    CollisionMonitorParams p;
    p.staticClearanceHorizon = 0;
    BOOST_CHECK_THROW(CollisionMonitor{p}, InvalidInput);
    World w;
    CollisionMonitor m;
    m.check(w, 0, Vec3(0, 0, 0.1), kHalf);
    BOOST_CHECK_THROW(m.check(w, 0, Vec3(0, 0, std::nan("")), kHalf), InvalidInput);
    BOOST_CHECK_THROW(m.check(w, std::nan(""), Vec3(0, 0, 1), kHalf), InvalidInput);
    BOOST_CHECK_THROW(m.check(w, 0, Vec3(0, 0, 1), Vec3(-1, 0, 0)), InvalidInput);
    BOOST_TEST(m.staticCollisions() == 1);
    BOOST_TEST(m.checks() == 1);
    BOOST_TEST(m.inStaticCollision());
}

BOOST_AUTO_TEST_CASE(events_record_each_entry_with_its_kind_even_in_one_step)
{
    // A person standing against a wall: stepping into the wall beside them starts
    // a static and a dynamic collision in the same check; both are recorded.
    World w;
    w.boxes = {wall(Vec3(3, 0, 1), Vec3(0.4, 4, 2))};
    Person p;
    p.waypoints = {Vec3(2.6, 0, 0), Vec3(2.6, 0.001, 0)};
    p.speed = 1e-3;
    w.people = {p};
    CollisionMonitor m;
    m.check(w, 0.0, Vec3(1.0, 0, 1), kHalf, Vec3(1, 0, 0));
    BOOST_TEST(m.events().empty());
    m.check(w, 0.1, Vec3(2.6, 0, 1), kHalf, Vec3(0.5, 0, 0));
    BOOST_TEST_REQUIRE(m.events().size() == 2u);
    BOOST_TEST(int(m.events()[0].kind) == int(CollisionEvent::Kind::Static));
    BOOST_TEST(int(m.events()[1].kind) == int(CollisionEvent::Kind::Dynamic));
    for (const CollisionEvent &e : m.events())
    {
        BOOST_TEST(e.time == 0.1);
        BOOST_TEST((e.position - Vec3(2.6, 0, 1)).norm() == 0.0);
        BOOST_TEST((e.velocity - Vec3(0.5, 0, 0)).norm() == 0.0);
    }
    // Staying inside adds nothing; leaving and coming back adds one static event.
    m.check(w, 0.2, Vec3(2.6, 0, 1), kHalf);
    m.check(w, 0.3, Vec3(1.0, 0, 1), kHalf);
    m.check(w, 0.4, Vec3(3.0, 1.5, 1), kHalf);
    BOOST_TEST_REQUIRE(m.events().size() == 3u);
    BOOST_TEST(int(m.events()[2].kind) == int(CollisionEvent::Kind::Static));
    BOOST_TEST(m.events()[2].time == 0.4);
    BOOST_CHECK_THROW(m.check(w, 0.5, Vec3(1, 0, 1), kHalf, Vec3(std::nan(""), 0, 0)),
                      InvalidInput);
    BOOST_TEST(m.events().size() == 3u);
    m.reset();
    BOOST_TEST(m.events().empty());
}
