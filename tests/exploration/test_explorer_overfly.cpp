// Altitude separation from the people (ExplorerParams::overflyClearance): once a person is
// detected and the bounds leave room, the robot climbs over the tallest person and the planner
// plans only there (with overflyRelease, until it finds nothing more up there); without room, or
// with it off, nothing changes.
#define BOOST_TEST_MODULE ExplorerOverfly
#include <algorithm>
#include <boost/test/unit_test.hpp>
#include <cmath>

#include "PeopleRig.h"

using namespace hire;
using namespace hire::test;

namespace
{
    const Box3 kUnderTable(Vec3(10.0, 1.4, 0.1), Vec3(11.45, 2.65, 0.6));

    /// A corridor 3 m wide of the given height and length with a 1.8 m walker pacing across it
    /// at x = 4, the robot taking off at 1 m facing it.
    Rig corridorWithWalker(double height, const ExplorerParams &params, double length = 8.0)
    {
        sim::World w = walledWorld("corridor", Vec3(length, 3, height));
        w.start = Vec3(1.5, 1.5, 1.0);
        w.startYaw = 0.0;
        w.people.push_back(walking("walker", Vec3(4.0, 0.5, 0.0), Vec3(4.0, 2.5, 0.0), 0.5));
        return Rig(w, params);
    }

    /// A 12 x 3 m corridor known but for the space under a table at its east end (a 0.05 m
    /// plate at 0.75 m against the north wall), out of the camera's range at take-off; the walker
    /// paces across it at x = 4. From above the walker's head the level camera sees under the
    /// plate only at grazing angles, from afar.
    Rig corridorWithTable(const ExplorerParams &params)
    {
        sim::World w = walledWorld("corridor_table", Vec3(12, 3, 2.5));
        w.boxes.push_back(solid("table", Vec3(10.0, 1.4, 0.75), Vec3(11.45, 2.65, 0.8)));
        w.start = Vec3(1.5, 1.5, 1.0);
        w.startYaw = 0.0;
        w.people.push_back(walking("walker", Vec3(4.0, 0.5, 0.0), Vec3(4.0, 2.5, 0.0), 0.5));
        return Rig(w, params,
                   [](OccupancyMap &map, const sim::World &world)
                   {
                       markKnown(map, world, world.bounds);
                       map.setBox(kUnderTable, VoxelState::Unknown);
                   });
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
    // 16 m long: the robot flies up there for a while before it finds nothing more.
    Rig rig = corridorWithWalker(2.5, ep, 16.0);
    const double tolerance = 0.5 * rig.map->resolution();
    double climbedAt = -1.0;        // first time at the altitude
    double releasedAt = kInfinity;  // the planner found nothing more up there
    double boundOver = -kInfinity;  // the planner's lower bound while over the people
    double lowestAfter = kInfinity, highest = -kInfinity;
    double worstLook = 0.0;  // flight direction off the camera axis once up, moving > 0.4 m/s
    rig.run(120.0,
            [&](double t, const ReferenceState &r)
            {
                const Vec3 &v = r.velocity;
                const bool over = rig.explorer->overflight() == exploration::Overflight::Over;
                if (over)
                    boundOver = lowerBound(rig);
                else if (climbedAt >= 0.0 && !std::isfinite(releasedAt))
                    releasedAt = t;
                if (over && v.head<2>().norm() > 0.4)
                    worstLook = std::max(
                        worstLook,
                        std::abs(std::remainder(r.yaw - std::atan2(v.y(), v.x()), 2.0 * M_PI)));
                const auto &altitude = rig.explorer->overflyAltitude();
                const double z = rig.sim->uav().position().z();
                highest = std::max(highest, z);
                if (altitude && climbedAt < 0.0 && z >= *altitude - tolerance)
                    climbedAt = t;
                if (over)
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
    BOOST_TEST_MESSAGE("at the altitude from "
                       << climbedAt << " s to " << releasedAt << " s; lowest between "
                       << lowestAfter << " m, highest " << highest << " m; worst look offset "
                       << worstLook);
    // Up within the run: a climb needs known free space above, which a level camera sees from
    // metres away only, and here all such space lies across the walker's line: the climbs that
    // would meet it, had it turned, are not flown (up at 32 s of the 16 m corridor, 37 s of the 8 m
    // one; before the turnable check the
    // first ones were broken off by escapes, and one met the walker at 44 s).
    BOOST_TEST_REQUIRE(climbedAt >= 0.0);
    BOOST_TEST(boundOver == altitude);  // the planner plans above the people only
    // Once up, the robot stays over the walker's head (tracking error aside) until the planner
    // finds nothing more up there, and in the map.
    BOOST_TEST(lowestAfter >= altitude - 2.0 * tolerance);
    BOOST_TEST(highest + validity::CollisionBox().halfExtents().z() <= 2.5);
    bool goalAfter = false;
    for (const auto &r : rig.explorer->iterations())
        if (r.time > climbedAt && r.time < releasedAt && std::isfinite(r.goal.z()))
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

namespace
{
    /// Runs the rig until the explorer completes or until `limit` (s).
    void runToCompletion(Rig &rig, double limit)
    {
        while (!rig.explorer->complete() && rig.sim->time() < limit)
            rig.run(rig.sim->time() + 5.0);
    }

    /// Share of the voxels under the table (0.1-0.7 m above the floor, 0.1 m in from its
    /// edges) that the map knows.
    double underTableKnown(const Rig &rig)
    {
        const double r = rig.map->resolution();
        const Vec3 &lo = kUnderTable.min(), &hi = kUnderTable.max();
        int known = 0, all = 0;
        for (double x = lo.x() + 0.5 * r; x < hi.x(); x += r)
            for (double y = lo.y() + 0.5 * r; y < hi.y(); y += r)
                for (double z = lo.z() + 0.5 * r; z < hi.z(); z += r)
                {
                    ++all;
                    known += rig.map->state(Vec3(x, y, z)) != VoxelState::Unknown;
                }
        return double(known) / all;
    }
}  // namespace

BOOST_AUTO_TEST_CASE(released_the_planner_gets_the_low_space_back_when_done_above)
{
    ExplorerParams ep;
    ep.initialSpin = false;
    ep.overflyRelease = false;  // the altitude stays the planner's floor
    Rig kept = corridorWithTable(ep);
    const double before = lowerBound(kept);
    runToCompletion(kept, 600.0);
    ep.overflyRelease = true;
    Rig rig = corridorWithTable(ep);
    runToCompletion(rig, 600.0);
    ExplorerParams off = ep;
    off.overflyClearance = 0.0;
    Rig control = corridorWithTable(off);
    runToCompletion(control, 600.0);
    BOOST_TEST_MESSAGE("under the table known: kept "
                       << underTableKnown(kept) << " at " << kept.sim->time() << " s, released "
                       << underTableKnown(rig) << " at " << rig.sim->time() << " s, overflight off "
                       << underTableKnown(control) << " at " << control.sim->time() << " s");
    BOOST_TEST_REQUIRE(kept.explorer->complete());
    BOOST_TEST_REQUIRE(rig.explorer->complete());
    BOOST_TEST_REQUIRE(control.explorer->complete());
    // Kept up there, it declares completion at 5.5 s with nothing under the table seen.
    BOOST_TEST((kept.explorer->overflight() == exploration::Overflight::Over));
    BOOST_TEST(underTableKnown(kept) < 0.05);
    // Given the low space back, it looks under the table as the robot that never climbed does
    // (0.70 and 1.0 of it: how far the camera sees in from the floor clearance depends on the
    // path flown past it).
    BOOST_TEST((rig.explorer->overflight() == exploration::Overflight::Released));
    BOOST_TEST(lowerBound(rig) == before);
    BOOST_TEST(underTableKnown(control) > 0.5);
    BOOST_TEST(underTableKnown(rig) > 0.5);
    // Below their heads only away from where the walker was seen: its line at x = 4 and the
    // columns within people_zone_radius (2 m) of it are the zone.
    const exploration::PeopleZone *zone = rig.explorer->peopleZone();
    BOOST_TEST_REQUIRE(zone != nullptr);
    BOOST_TEST(zone->contains(Vec3(4.0, 1.5, 1.0)));
    BOOST_TEST(!zone->contains(Vec3(10.5, 2.0, 0.5)));  // the table
    bool descent = false, lowGoal = false;
    for (const auto &r : rig.explorer->iterations())
    {
        descent = descent || r.action == exploration::LoopAction::Descent;
        if (!descent || !(r.goal.z() < *rig.explorer->overflyAltitude()))
            continue;
        lowGoal = true;
        BOOST_TEST(!zone->contains(r.goal));
    }
    BOOST_TEST(descent);
    BOOST_TEST(lowGoal);  // it flew below the people's heads again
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
