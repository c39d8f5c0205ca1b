// Altitude separation from the people (ExplorerParams::overflyClearance): once a person is
// detected and the bounds leave room, the robot climbs over the tallest person and the planner
// plans only there; without room, or with it off, nothing changes.
#define BOOST_TEST_MODULE ExplorerOverfly
#include <algorithm>
#include <boost/test/unit_test.hpp>
#include <cmath>

#include "PeopleRig.h"

using namespace hire;
using namespace hire::test;

namespace
{
    /// An 8 x 3 m corridor of the given height with a 1.8 m walker pacing across it at x = 4,
    /// the robot taking off at 1 m facing it.
    Rig corridorWithWalker(double height, const ExplorerParams &params)
    {
        sim::World w = walledWorld("corridor", Vec3(8, 3, height));
        w.start = Vec3(1.5, 1.5, 1.0);
        w.startYaw = 0.0;
        w.people.push_back(walking("walker", Vec3(4.0, 0.5, 0.0), Vec3(4.0, 2.5, 0.0), 0.5));
        return Rig(w, params);
    }

    double lowerBound(const Rig &rig)
    {
        return rig.si->getStateSpace()->as<spaces::PositionYawStateSpace>()->bounds().min().z();
    }

    /// The rig saw the walker and nothing of the overflight happened: no altitude, no climb, the
    /// planner's lower bound as it was.
    void checkNoOverflight(const Rig &rig, double boundBefore)
    {
        BOOST_TEST_REQUIRE(rig.sawPeople);
        BOOST_TEST(!rig.explorer->overflyAltitude().has_value());
        BOOST_TEST(rig.explorer->overflyClimbs() == 0);
        BOOST_TEST(lowerBound(rig) == boundBefore);
    }

    /// The planner's robot box half height (robot + planning margin) of the rig's checker.
    double plannerHalfHeight()
    {
        return validity::CollisionBox().checkedHalfExtents().z();
    }
}  // namespace

BOOST_AUTO_TEST_CASE(a_robot_that_has_seen_people_climbs_over_them_and_plans_above)
{
    ExplorerParams ep;
    ep.initialSpin = false;  // the walker is in view from the first frame
    Rig rig = corridorWithWalker(2.5, ep);
    const double tolerance = 0.5 * rig.map->resolution();
    double climbedAt = -1.0;  // first time at the altitude
    double lowestAfter = kInfinity, highest = -kInfinity;
    double worstLook = 0.0;  // flight direction off the camera axis once up, moving > 0.4 m/s
    rig.run(90.0,
            [&](double t, const ReferenceState &r)
            {
                const Vec3 &v = r.velocity;
                if (climbedAt >= 0.0 && v.head<2>().norm() > 0.4)
                    worstLook = std::max(
                        worstLook,
                        std::abs(std::remainder(r.yaw - std::atan2(v.y(), v.x()), 2.0 * M_PI)));
                const auto &altitude = rig.explorer->overflyAltitude();
                const double z = rig.sim->uav().position().z();
                highest = std::max(highest, z);
                if (altitude && climbedAt < 0.0 && z >= *altitude - tolerance)
                    climbedAt = t;
                if (climbedAt >= 0.0)
                    lowestAfter = std::min(lowestAfter, z);
            });
    BOOST_TEST_REQUIRE(rig.sawPeople);
    BOOST_TEST_REQUIRE(rig.explorer->overflyAltitude().has_value());
    const double altitude = *rig.explorer->overflyAltitude();
    // The planner's box overfly_clearance above the 1.8 m walker.
    BOOST_TEST(altitude == 1.8 + ep.overflyClearance + plannerHalfHeight(),
               boost::test_tools::tolerance(1e-9));
    // How it gets up is not the point: by a climb, a goal the planner chose up there, or an
    // escape from the walker that ended above its head (with the tour order over goal regions,
    // escapes at 31 and 33 s); the bound is raised once it is at the altitude, whichever it was.
    BOOST_TEST_MESSAGE("climbs " << rig.explorer->overflyClimbs());
    BOOST_TEST_MESSAGE("at the altitude from " << climbedAt << " s; lowest after " << lowestAfter
                                               << " m, highest " << highest
                                               << " m; worst look offset " << worstLook);
    // Up within the run: a climb needs known free space above, which a level camera sees from
    // metres away only, and here all such space lies across the walker's line: the climbs that
    // would meet it, had it turned, are not flown (up after 35 s; before the turnable check the
    // first ones were broken off by escapes, and one met the walker at 44 s).
    BOOST_TEST_REQUIRE(climbedAt >= 0.0);
    BOOST_TEST(lowerBound(rig) == altitude);  // the planner plans above the people only
    // Once up, the robot stays over the walker's head (tracking error aside) and in the map.
    BOOST_TEST(lowestAfter >= altitude - 2.0 * tolerance);
    BOOST_TEST(highest + validity::CollisionBox().halfExtents().z() <= 2.5);
    bool goalAfter = false;
    for (const auto &r : rig.explorer->iterations())
        if (r.time > climbedAt && std::isfinite(r.goal.z()))
        {
            goalAfter = true;
            BOOST_TEST(r.goal.z() >= altitude);
        }
    BOOST_TEST(goalAfter);  // it went on exploring up there
    // Up there nobody can walk into it: the planned yaw is flown, not the look-where-you-fly cone
    // (which holds at the people's height: test_explorer_people).
    BOOST_TEST(worstLook > ep.lookOffset + 0.15);
    BOOST_TEST(rig.sim->monitor().dynamicCollisions() == 0);
    BOOST_TEST(rig.sim->monitor().staticCollisions() == 0);
}

BOOST_AUTO_TEST_CASE(no_room_above_the_people_changes_nothing)
{
    // 2.2 m: the planner's 0.4 m box 0.1 m above a 1.8 m person does not fit below the top.
    ExplorerParams ep;
    ep.initialSpin = false;
    Rig rig = corridorWithWalker(2.2, ep);
    const double before = lowerBound(rig);
    rig.run(8.0);
    checkNoOverflight(rig, before);
}

BOOST_AUTO_TEST_CASE(control_with_overflight_off_the_robot_stays_low)
{
    ExplorerParams ep;
    ep.initialSpin = false;
    ep.overflyClearance = 0.0;
    Rig rig = corridorWithWalker(2.5, ep);
    const double before = lowerBound(rig);
    rig.run(20.0);
    checkNoOverflight(rig, before);
    // The planner still chooses goals in the people's height band.
    int low = 0;
    for (const auto &r : rig.explorer->iterations())
        low += std::isfinite(r.goal.z()) && r.goal.z() < 1.8 + 0.1 + plannerHalfHeight();
    BOOST_TEST(low > 0);
}

BOOST_AUTO_TEST_CASE(overflight_parameters_are_range_checked)
{
    ExplorerParams ep;
    ep.overflyClearance = -0.1;
    BOOST_CHECK_THROW(ep.validate(), InvalidInput);
    ep.overflyClearance = 0.1;
    ep.overflyReach = 11.0;
    BOOST_CHECK_THROW(ep.validate(), InvalidInput);
    ep.overflyReach = 3.0;
    BOOST_CHECK_NO_THROW(ep.validate());
}
