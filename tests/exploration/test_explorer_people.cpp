// The exploration loop's dynamic module (paper Sec. IV-D, issue "dynamic environments"): people are
// masked out of the map, block trajectories (path re-selection rather than a stop), make a
// hovering robot side-step, and are tracked with boxes that grow while they are unseen.
#define BOOST_TEST_MODULE ExplorerPeople
#include <ompl/base/SpaceInformation.h>
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <functional>
#include <memory>
#include <optional>

#include "hire/exploration/Explorer.h"
#include "hire/planners/PlannerFactory.h"
#include "hire/sim/Simulator.h"
#include "hire/spaces/PositionYawStateSpace.h"
#include "hire/validity/OctomapMotionValidator.h"

#include "PeopleRig.h"

using namespace hire;
using namespace hire::test;
using exploration::LoopAction;
using exploration::ReplanReason;

namespace
{
    // ---------------------------------------------------------------------------------------
    // 1. A person standing in a corridor does not become a wall.

    const Vec3 kStandingAt(4.0, 1.5, 0.0);

    Rig corridorWithStandingPerson(bool feedPeople,
                                   double overflyClearance = ExplorerParams().overflyClearance)
    {
        sim::World w = walledWorld("corridor", Vec3(8, 3, 2.5));
        w.start = Vec3(1.5, 1.5, 1.0);
        w.startYaw = 0.0;
        w.people.push_back(standing(kStandingAt));
        ExplorerParams ep;
        ep.initialSpin = false;  // keep the person in view from the first frame
        ep.overflyClearance = overflyClearance;
        Rig rig(w, ep);
        rig.feedPeople = feedPeople;
        return rig;
    }
}  // namespace

BOOST_AUTO_TEST_CASE(a_standing_person_is_not_mapped_as_an_obstacle)
{
    Rig rig = corridorWithStandingPerson(true);
    rig.run(5.0);
    BOOST_TEST(rig.sawPeople);
    BOOST_TEST(!rig.explorer->people().empty());  // still tracked at the end
    const Box3 person = rig.world.people[0].boxAt(rig.sim->time());
    // Above the floor voxels the person stands on.
    const Box3 body(person.min() + Vec3(0, 0, 0.2), person.max());
    const int onPerson = occupiedIn(rig.explorer->map(), body);
    BOOST_TEST_MESSAGE("occupied voxels in the person's box: " << onPerson);
    BOOST_TEST(onPerson == 0);
    const Vec3 c = body.center();
    BOOST_TEST(rig.explorer->map().isBoxFree(c, 0.5 * body.sizes(), UnknownPolicy::Free));
    // The walls were mapped meanwhile.
    const int walls = occupiedIn(rig.explorer->map(), Box3(Vec3(0, 0, 0.2), Vec3(8, 0.3, 2.0))) +
                      occupiedIn(rig.explorer->map(), Box3(Vec3(0, 2.7, 0.2), Vec3(8, 3, 2.0)));
    BOOST_TEST_MESSAGE("occupied wall voxels: " << walls);
    BOOST_TEST(walls > 100);
    BOOST_TEST(rig.sim->monitor().dynamicCollisions() == 0);
}

namespace
{
    /// Largest angle (rad) between the reference's direction of flight and its yaw while the
    /// reference moves faster than minSpeed, exploring the standing-person corridor for 40 s.
    /// Side-steps are left out (3 s from each): they keep facing the person they avoid.
    double worstLookOffset(double minSpeed, bool &sawPeople)
    {
        // At the people's height (over them the planned yaw is flown: test_explorer_overfly).
        Rig rig = corridorWithStandingPerson(true, 0.0);
        double worst = 0.0, lastEscape = -1e9;
        int escapes = 0;
        rig.run(40.0,
                [&](double t, const ReferenceState &r)
                {
                    if (rig.explorer->escapes() != escapes)
                    {
                        escapes = rig.explorer->escapes();
                        lastEscape = t;
                    }
                    const Vec3 &v = r.velocity;
                    if (t - lastEscape > 3.0 && v.head<2>().norm() > minSpeed)
                        worst = std::max(worst, std::abs(std::remainder(
                                                    r.yaw - std::atan2(v.y(), v.x()), 2.0 * M_PI)));
                });
        sawPeople = rig.sawPeople;
        return worst;
    }
}  // namespace

BOOST_AUTO_TEST_CASE(a_robot_that_has_seen_people_looks_where_it_flies)
{
    // Checked above 0.4 m/s: the yaw follows at its rate limit, so it trails a curve that turns
    // faster than that for a moment.
    bool sawPeople = false;
    const double offset = ExplorerParams().lookOffset;
    const double looking = worstLookOffset(0.4, sawPeople);
    BOOST_TEST(sawPeople);
    BOOST_TEST_MESSAGE("worst flight direction off the camera axis: " << looking << " rad");
    BOOST_TEST(looking <= offset + 0.15);
}

BOOST_AUTO_TEST_CASE(without_people_the_planned_yaw_is_flown_unchanged)
{
    // lookOffset applies once people have been detected: a static world flies as before.
    std::vector<ReferenceState> refs[2];
    for (int k = 0; k < 2; ++k)
    {
        sim::World w = walledWorld("corridor", Vec3(8, 3, 2.5));
        w.start = Vec3(1.5, 1.5, 1.0);
        ExplorerParams ep;
        ep.lookOffset = k == 0 ? ExplorerParams().lookOffset : M_PI;
        Rig rig(w, ep);
        rig.run(30.0, [&](double, const ReferenceState &r) { refs[k].push_back(r); });
        BOOST_TEST(!rig.sawPeople);
    }
    BOOST_TEST_REQUIRE(refs[0].size() == refs[1].size());
    double moved = 0.0;
    for (std::size_t i = 0; i < refs[0].size(); ++i)
    {
        BOOST_TEST(refs[0][i].yaw == refs[1][i].yaw);
        BOOST_TEST((refs[0][i].position - refs[1][i].position).norm() == 0.0);
        if (i > 0)
            moved += (refs[0][i].position - refs[0][i - 1].position).norm();
    }
    BOOST_TEST(moved > 3.0);  // it explored meanwhile
}

BOOST_AUTO_TEST_CASE(control_an_untracked_standing_person_is_mapped_as_an_obstacle)
{
    Rig rig = corridorWithStandingPerson(false);
    rig.run(5.0);
    BOOST_TEST(rig.sawPeople);
    BOOST_TEST(rig.explorer->people().empty());
    const Box3 person = rig.world.people[0].boxAt(rig.sim->time());
    const Box3 body(person.min() + Vec3(0, 0, 0.2), person.max());
    const int onPerson = occupiedIn(rig.explorer->map(), body);
    BOOST_TEST_MESSAGE("occupied voxels in the untracked person's box: " << onPerson);
    BOOST_TEST(onPerson > 20);
}

// ---------------------------------------------------------------------------------------------
// 2. A person standing on the chosen path: re-selection, not a stop.

namespace
{
    // A 1.2 m wide, 2 m high corridor: a 0.5 m person in its middle leaves 0.35 m on either side
    // and 0.1 m above, too little for the 0.5 x 0.5 x 0.3 m robot. The first 8 m were seen
    // (known) before the person stepped in, the rest is unknown.
    const Vec3 kBlockerAt(5.0, 0.75, 0.0);
    const Vec3 kBlockerSize(0.5, 0.5, 2.0);

    Rig blockedCorridor()
    {
        sim::World w = walledWorld("narrow", Vec3(14, 1.5, 2.3), 2.1);
        w.start = Vec3(3.0, 0.75, 1.0);
        w.startYaw = 0.0;
        w.people.push_back(standing(kBlockerAt, kBlockerSize));
        ExplorerParams ep;
        ep.initialSpin = false;
        return Rig(w, ep,
                   [](OccupancyMap &m, const sim::World &world)
                   { markKnown(m, world, Box3(Vec3(0, 0, 0), Vec3(8, 1.5, 2.3))); });
    }
}  // namespace

BOOST_AUTO_TEST_CASE(a_person_blocking_the_path_leads_to_reselection_not_a_stop)
{
    Rig rig = blockedCorridor();
    const Box3 person = rig.world.people[0].boxAt(0.0);
    const Vec3 half = validity::CollisionBox().halfExtents();
    int throughPerson = 0;
    double farthest = rig.sim->uav().position().x();
    rig.run(4.0,
            [&](double, const ReferenceState &r)
            {
                const Box3 robot(r.position - half, r.position + half);
                if ((robot.intersection(person).sizes().array() > 1e-9).all())
                    ++throughPerson;
                farthest = std::max(farthest, r.position.x());
            });
    int reselected = 0, reselectedSpline = 0;
    for (const auto &r : rig.explorer->iterations())
    {
        BOOST_TEST_MESSAGE("t " << r.time << " " << toString(r.reason) << ": " << r.status() << ", "
                                << r.reselections << " re-selections, spline " << r.spline);
        reselected += r.reselections > 0;
        reselectedSpline += r.reselections > 0 && r.spline;
    }
    BOOST_TEST(rig.sawPeople);
    BOOST_TEST(!rig.explorer->people().empty());
    // The planner's first choice crosses the person (the roadmap does not know people): the loop
    // re-selects, and a re-selected path is flown.
    BOOST_TEST(reselected > 0);
    BOOST_TEST(reselectedSpline > 0);
    BOOST_TEST(farthest > 3.5);
    // No reference handed out puts the robot box into the person's box, nor does the robot get
    // there.
    BOOST_TEST(throughPerson == 0);
    BOOST_TEST(rig.sim->monitor().dynamicCollisions() == 0);
    BOOST_TEST(rig.sim->monitor().staticCollisions() == 0);
}

// Regression: a selection rejected because a person blocks its trajectory used to count as a
// visit of its goal (HIRE::selectPath, ++goalVisits_) and a failed re-selection set complete;
// with the only frontier behind a standing person the explorer declared exploration complete
// within ~4 s although 6 m of corridor were unknown.
BOOST_AUTO_TEST_CASE(a_person_blocking_the_only_frontier_does_not_end_exploration)
{
    Rig rig = blockedCorridor();
    rig.run(8.0);
    BOOST_TEST(!rig.explorer->complete());
}

// ---------------------------------------------------------------------------------------------
// 3. A hovering robot side-steps a person walking into it.

namespace
{
    /// Edits of the known room before the run: its world (extra walls, the start) and its map
    /// (after the ground truth was marked known).
    struct RoomEdits
    {
        std::function<void(sim::World &)> world;
        std::function<void(OccupancyMap &)> map;
    };

    /// A fully known 4 x 4 m room (nothing left to explore: the robot hovers) and a person
    /// walking straight at the robot, which faces it.
    Rig knownRoomWithWalker(const ExplorerParams &ep, bool feedPeople,
                            const RoomEdits &edits = RoomEdits())
    {
        sim::World w = walledWorld("room", Vec3(4, 4, 2.5));
        w.start = Vec3(2.0, 1.2, 1.0);
        w.startYaw = M_PI / 2;
        w.people.push_back(walking("walker", Vec3(2.0, 3.5, 0.0), Vec3(2.0, 0.4, 0.0), 0.5));
        if (edits.world)
            edits.world(w);
        Rig rig(w, ep,
                [edits](OccupancyMap &m, const sim::World &world)
                {
                    markKnown(m, world, world.bounds);
                    if (edits.map)
                        edits.map(m);
                });
        rig.feedPeople = feedPeople;
        return rig;
    }

    ExplorerParams hoverParams()
    {
        ExplorerParams ep;
        ep.initialSpin = false;
        ep.completeAfter = 100;     // keep the loop running (a complete explorer no longer escapes)
        ep.overflyClearance = 0.0;  // the side-steps at the people's height are under test
        return ep;
    }

    // The walker passes the start at about 3.6 s and reaches its far end at 6.2 s; it returns
    // from behind the robot afterwards, where a forward camera cannot see it.
    constexpr double kWalkDuration = 6.0;
}  // namespace

BOOST_AUTO_TEST_CASE(a_hovering_robot_side_steps_a_person_walking_into_it)
{
    Rig rig = knownRoomWithWalker(hoverParams(), true);
    rig.run(kWalkDuration);
    for (const auto &r : rig.explorer->iterations())
        BOOST_TEST_MESSAGE("t " << r.time << " " << toString(r.reason) << " " << r.status());
    BOOST_TEST(rig.sawPeople);
    BOOST_TEST(rig.explorer->escapes() > 0);
    BOOST_TEST(!rig.explorer->complete());
    BOOST_TEST(rig.sim->monitor().dynamicCollisions() == 0);
    BOOST_TEST(rig.sim->monitor().staticCollisions() == 0);
    // It left the walker's line (x = 2) by more than the two half widths.
    BOOST_TEST(std::abs(rig.sim->uav().position().x() - 2.0) > 0.5);
    BOOST_TEST_MESSAGE(rig.explorer->escapes()
                       << " escapes, min dynamic clearance "
                       << rig.sim->monitor().minClearanceDynamic() << ", robot at "
                       << rig.sim->uav().position().transpose());
}

// Regression (corridor_dynamic_9 seed 2, 118.9 s): a robot hovering beside space it had not
// seen, closer than escapeMargin, found every side-step blocked at its start by that margin and
// stayed on a tracked walker's line until it was hit. The patch here is unknown space 0.05-0.25 m
// behind the robot box (outside it, partly inside its margin), where the camera does not look.
BOOST_AUTO_TEST_CASE(a_robot_hovering_inside_its_margin_of_unknown_space_still_side_steps)
{
    const Box3 patch(Vec3(1.8, 0.7, 0.9), Vec3(2.2, 0.9, 1.1));
    ExplorerParams ep = hoverParams();
    ep.takeoffClearance = validity::CollisionBox().halfExtents();  // take-off frees the body only
    RoomEdits edits;
    edits.map = [patch](OccupancyMap &m) { m.setBox(patch, VoxelState::Unknown); };
    Rig rig = knownRoomWithWalker(ep, true, edits);
    BOOST_TEST(!rig.map->isBoxFree(
        rig.sim->uav().position(),
        validity::CollisionBox().halfExtents() + Vec3::Constant(hoverParams().escapeMargin),
        UnknownPolicy::Occupied));
    rig.run(kWalkDuration);
    BOOST_TEST(rig.sawPeople);
    BOOST_TEST(rig.explorer->escapes() > 0);
    BOOST_TEST(rig.sim->monitor().dynamicCollisions() == 0);
    BOOST_TEST(rig.sim->monitor().staticCollisions() == 0);
    BOOST_TEST(std::abs(rig.sim->uav().position().x() - 2.0) > 0.5);
}

// Regression (floorplan2_dynamic_5 seed 1, 72.8 s, with grown predictions): a voxel mostly inside
// a thin wall was mapped free by rays grazing the wall's face. The robot hovered inside its escape
// margin of other space, so the side-step's path kept only the bare robot box, which the map
// showed clear of the wall's mapped voxels, and it flew into the wall. Here the wall (y 1.43-1.51)
// is beside the +x side-step, mapped one voxel row too far north (row 1.4-1.5 free, 1.5-1.6
// occupied) where the camera does not look; unknown space 0.07 m behind the robot box leaves its
// start 0.05 m of clearance. A path that keeps that clearance reaches the mapped row; the bare box
// does not.
BOOST_AUTO_TEST_CASE(a_side_step_keeps_the_clearance_its_start_has_past_a_wall_mapped_too_thin)
{
    ExplorerParams ep = hoverParams();
    ep.takeoffClearance = validity::CollisionBox().halfExtents();  // take-off frees the body only
    RoomEdits edits;
    edits.world = [](sim::World &w)
    {
        w.start = Vec3(2.02, 1.22, 1.0);
        w.boxes.push_back(solid("thin wall", Vec3(2.42, 1.43, 0.0), Vec3(2.58, 1.51, 2.5)));
    };
    edits.map = [](OccupancyMap &m)
    {
        m.setBox(Box3(Vec3(1.78, 0.81, 0.9), Vec3(2.18, 0.89, 1.1)), VoxelState::Unknown);
        m.setBox(Box3(Vec3(2.405, 1.405, 0.0), Vec3(2.595, 1.495, 2.5)), VoxelState::Free);
        m.setBox(Box3(Vec3(2.405, 1.505, 0.0), Vec3(2.595, 1.595, 2.5)), VoxelState::Occupied);
    };
    Rig rig = knownRoomWithWalker(ep, true, edits);
    const Vec3 start = rig.sim->uav().position();
    const Vec3 half = validity::CollisionBox().halfExtents();
    // The set-up: the bare box passes the wall in the map, the box grown by the start's 0.05 m
    // does not, and the start lacks the 0.075 m step above that.
    BOOST_TEST(rig.map->isSegmentFree(start, start + Vec3(1, 0, 0), half, UnknownPolicy::Occupied));
    BOOST_TEST(!rig.map->isSegmentFree(start, start + Vec3(1, 0, 0), half + Vec3::Constant(0.05),
                                       UnknownPolicy::Occupied));
    BOOST_TEST(rig.map->isBoxFree(start, half + Vec3::Constant(0.05), UnknownPolicy::Occupied));
    BOOST_TEST(!rig.map->isBoxFree(start, half + Vec3::Constant(0.075), UnknownPolicy::Occupied));
    rig.run(kWalkDuration);
    BOOST_TEST(rig.sawPeople);
    BOOST_TEST(rig.explorer->escapes() > 0);
    BOOST_TEST(rig.sim->monitor().staticCollisions() == 0);
    BOOST_TEST(rig.sim->monitor().dynamicCollisions() == 0);
    BOOST_TEST(std::abs(rig.sim->uav().position().x() - 2.0) > 0.5);
}

BOOST_AUTO_TEST_CASE(control_without_people_the_hovering_robot_is_hit)
{
    Rig rig = knownRoomWithWalker(hoverParams(), false);
    rig.run(kWalkDuration);
    BOOST_TEST(rig.sawPeople);
    BOOST_TEST(rig.explorer->escapes() == 0);
    BOOST_TEST(rig.sim->monitor().dynamicCollisions() > 0);
}

namespace
{
    /// The value measured (ExplorerParams::refugeClearance).
    constexpr double kRefugeClearance = 0.35;

    /// The known room with walls that leave a 1.1 m lane along the walker's line (x 1.45-2.55):
    /// no side-step fits (the robot box with its escape margin is 0.8 m wide), only up.
    Rig walkerInANarrowLane(double refugeClearance)
    {
        ExplorerParams ep = hoverParams();
        ep.refugeClearance = refugeClearance;
        RoomEdits edits;
        edits.world = [](sim::World &w)
        {
            w.boxes.push_back(solid("lane west", Vec3(1.3, 0.0, 0.0), Vec3(1.45, 4.0, 2.5)));
            w.boxes.push_back(solid("lane east", Vec3(2.55, 0.0, 0.0), Vec3(2.7, 4.0, 2.5)));
        };
        return knownRoomWithWalker(ep, true, edits);
    }
}  // namespace

// IV-D "hover safely when nothing is feasible": with refugeClearance on, a hovering robot that a
// walker comes at along a lane too narrow to side-step in climbs above the walker's head, and the
// walker passes underneath.
BOOST_AUTO_TEST_CASE(a_hovering_robot_with_no_side_step_climbs_over_a_walker)
{
    Rig rig = walkerInANarrowLane(kRefugeClearance);
    double lowestOverWalker = kInfinity;  // robot height while the boxes overlap in x and y
    rig.run(kWalkDuration,
            [&](double, const ReferenceState &)
            {
                const Vec3 p = rig.sim->uav().position();
                const Vec3 walker = rig.sim->world().peopleAt(rig.sim->time()).front().position;
                if ((p - walker).head<2>().cwiseAbs().maxCoeff() < 0.5)
                    lowestOverWalker = std::min(lowestOverWalker, p.z());
            });
    BOOST_TEST(rig.sawPeople);
    BOOST_TEST(rig.explorer->refuges() > 0);
    BOOST_TEST(rig.sim->monitor().dynamicCollisions() == 0);
    BOOST_TEST(rig.sim->monitor().staticCollisions() == 0);
    // The walker passed underneath: the robot box's bottom about refugeClearance above its 1.8 m.
    const double refuge = 1.8 + kRefugeClearance + validity::CollisionBox().halfExtents().z();
    BOOST_TEST(lowestOverWalker < kInfinity);
    BOOST_TEST(lowestOverWalker >= refuge - 0.05);
}

// Control: with it off, the robot in that lane has nowhere to go and the walker hits it.
BOOST_AUTO_TEST_CASE(control_with_no_climb_the_robot_in_the_lane_is_hit)
{
    Rig rig = walkerInANarrowLane(0.0);
    rig.run(kWalkDuration);
    BOOST_TEST(rig.sawPeople);
    BOOST_TEST(rig.explorer->refuges() == 0);
    BOOST_TEST(rig.sim->monitor().dynamicCollisions() > 0);
}

namespace
{
    /// A robot hovering on a walker's line in a long known room (free 2.5 m on either side, 4.5 m
    /// behind it), facing the walker: how far it ran ahead on the line (down the room while its
    /// box overlapped the walker's lane) and the dynamic contacts over the walk.
    struct LineEscape
    {
        double ranAhead{0.0};
        int contacts{0};
        int escapes{0};
    };

    LineEscape escapeFromAWalkersLine(double escapeHorizon)
    {
        ExplorerParams ep = hoverParams();
        ep.escapeHorizon = escapeHorizon;
        ep.hoverScanRate = 0.0;  // keep facing the walker: it stays in view
        sim::World w = walledWorld("hall", Vec3(6, 10, 2.5));
        w.start = Vec3(3.0, 5.0, 1.0);
        w.startYaw = M_PI / 2;
        w.people.push_back(walking("walker", Vec3(3.0, 9.5, 0.0), Vec3(3.0, 0.4, 0.0), 0.5));
        Rig rig(w, ep,
                [](OccupancyMap &m, const sim::World &world)
                { markKnown(m, world, world.bounds); });
        LineEscape out;
        const double laneHalfWidth = 0.5;  // the robot's and the walker's half widths
        rig.run(20.0,
                [&](double, const ReferenceState &)
                {
                    const Vec3 p = rig.sim->uav().position();
                    if (std::abs(p.x() - 3.0) < laneHalfWidth)
                        out.ranAhead = std::max(out.ranAhead, w.start.y() - p.y());
                });
        out.contacts = rig.sim->monitor().dynamicCollisions();
        out.escapes = rig.explorer->escapes();
        BOOST_TEST(rig.sawPeople);
        BOOST_TEST(rig.sim->monitor().staticCollisions() == 0);
        return out;
    }
}  // namespace

// Regression (floorplan2_dynamic_5 seed 4, 123.4 s): side-steps scored over the hard check's 2 s
// went along a walker's line, ahead of it (the step keeps the gap for 2 s while the walker
// gains), step after step, and the walker caught the robot. Scored over escapeHorizon the step
// leaves the line.
BOOST_AUTO_TEST_CASE(a_side_step_leaves_a_walkers_line_rather_than_running_ahead_on_it)
{
    const LineEscape across = escapeFromAWalkersLine(ExplorerParams().escapeHorizon);
    BOOST_TEST_MESSAGE("ran " << across.ranAhead << " m ahead on the line, " << across.escapes
                              << " escapes");
    BOOST_TEST(across.escapes > 0);
    BOOST_TEST(across.ranAhead < 0.5);
    BOOST_TEST(across.contacts == 0);
    // Control: scored over 2 s, each step runs ahead on the line.
    const LineEscape along = escapeFromAWalkersLine(2.0);
    BOOST_TEST_MESSAGE("control: ran " << along.ranAhead << " m ahead on the line, "
                                       << along.escapes << " escapes");
    BOOST_TEST(along.ranAhead > 2.0);
}

BOOST_AUTO_TEST_CASE(escape_gap_zero_still_escapes_a_predicted_overlap)
{
    // escapeGap is a required gap; 0 still side-steps when the prediction overlaps the robot.
    ExplorerParams ep = hoverParams();
    ep.escapeGap = 0.0;
    Rig rig = knownRoomWithWalker(ep, true);
    rig.run(kWalkDuration);
    BOOST_TEST(rig.explorer->escapes() > 0);
    BOOST_TEST(rig.sim->monitor().dynamicCollisions() == 0);
}

// ---------------------------------------------------------------------------------------------
// Watching while hovering: a scan with nobody tracked, facing a person who left the view.

BOOST_AUTO_TEST_CASE(a_hovering_robot_scans_at_the_scan_rate_and_keeps_its_yaw_at_zero)
{
    for (const double rate : {0.4, 0.0})
    {
        ExplorerParams ep = hoverParams();
        ep.hoverScanRate = rate;
        sim::World w = walledWorld("room", Vec3(4, 4, 2.5));
        w.start = Vec3(2.0, 1.2, 1.0);
        Rig rig(w, ep,
                [](OccupancyMap &m, const sim::World &world)
                { markKnown(m, world, world.bounds); });
        const Vec3 start = rig.sim->uav().position();
        double turned = 0.0, last = rig.sim->uav().yaw();
        rig.run(3.0,
                [&](double, const ReferenceState &)
                {
                    const double y = rig.sim->uav().yaw();
                    turned += std::abs(std::remainder(y - last, 2.0 * M_PI));
                    last = y;
                });
        BOOST_TEST_MESSAGE("scan rate " << rate << ": turned " << turned << " rad in 3 s");
        if (rate > 0.0)
            BOOST_TEST(turned > 0.8 * rate * 3.0);
        else
            BOOST_TEST(turned < 0.05);
        BOOST_TEST((rig.sim->uav().position() - start).norm() < 0.1);  // it hovered
    }
}

BOOST_AUTO_TEST_CASE(a_hovering_robot_keeps_a_person_walking_out_of_its_view_in_sight)
{
    // The robot hovers at (1.5, 2) facing +x; a walker crosses 0.8 m in front of it, leaves the
    // 86 deg view to the right, turns at the wall and comes back. A robot that tracks it turns
    // to where it would be; the control (same hover, detections not handed over, scan off) keeps
    // its yaw and loses the walker for the whole out-and-back.
    double gaps[2] = {0, 0};
    for (const bool fed : {true, false})
    {
        sim::World w = walledWorld("room", Vec3(4, 4, 2.5));
        w.start = Vec3(1.5, 2.0, 1.0);
        w.startYaw = 0.0;
        w.people.push_back(walking("crosser", Vec3(2.3, 3.5, 0.0), Vec3(2.3, 0.4, 0.0), 0.5));
        ExplorerParams ep = hoverParams();
        ep.hoverScanRate = 0.0;
        ep.escapeGap = 0.0;  // it passes 0.3 m from the robot box: no side-step, only watching
        Rig rig(w, ep,
                [](OccupancyMap &m, const sim::World &world)
                { markKnown(m, world, world.bounds); });
        rig.feedPeople = fed;
        double gap = 0.0, longest = 0.0;
        std::string timeline;
        for (double t = 0.1; t < 12.0; t += 0.1)
        {
            rig.run(t);
            const bool inView = !rig.sim->detectPeople().empty();
            timeline += inView ? '+' : '.';
            gap = inView || !rig.sawPeople ? 0.0 : gap + 0.1;
            longest = std::max(longest, gap);
        }
        BOOST_TEST_MESSAGE("fed " << fed << ": in view every 0.1 s " << timeline);
        BOOST_TEST(rig.sim->monitor().dynamicCollisions() == 0);
        gaps[fed ? 0 : 1] = longest;
    }
    BOOST_TEST(gaps[1] > 2.0);  // the control loses it for the out-and-back
                                // Watching finds it again a second sooner (2.5 vs 3.5 s measured;
                                // the turn is yaw-rate bound).
    BOOST_TEST(gaps[0] < gaps[1] - 0.7);
}

// ---------------------------------------------------------------------------------------------
// Recovery from a wall contact (a tracking error): every path is blocked at its start.

BOOST_AUTO_TEST_CASE(a_robot_touching_a_wall_moves_away_and_explores_on)
{
    {
        sim::World w = walledWorld("corridor", Vec3(8, 3, 2.5));
        w.start = Vec3(0.15 + 0.25 - 0.04, 1.5, 1.0);  // the robot box 4 cm into the west wall
        w.startYaw = 0.0;
        ExplorerParams ep;
        Rig rig(w, ep,
                [](OccupancyMap &m, const sim::World &world)
                { markKnown(m, world, Box3(Vec3(0, 0, 0), Vec3(1.2, 3, 2.5))); });
        rig.run(20.0);
        int blocked = 0, recoveries = 0;
        for (const auto &r : rig.explorer->iterations())
        {
            blocked += r.reason == ReplanReason::PathBlocked;
            recoveries += r.action == LoopAction::Recovery;
        }
        BOOST_TEST_MESSAGE(blocked << " blocked, " << recoveries << " recoveries, robot at "
                                   << rig.sim->uav().position().transpose() << ", known "
                                   << rig.explorer->map().knownVoxelCount());
        // It left the wall and explored on instead of replanning against the contact.
        BOOST_TEST(rig.sim->uav().position().x() > 1.5);
        BOOST_TEST(blocked < 10);
        BOOST_TEST(rig.sim->monitor().staticCollisions() <= 1);  // the contact it started in
    }
}

// Regression: once complete() was true, Explorer::update returned the hover reference before the
// escape check, so a robot that kept hovering after completion was walked into.
BOOST_AUTO_TEST_CASE(a_completed_explorer_still_side_steps)
{
    ExplorerParams ep = hoverParams();
    ep.completeAfter = 1;
    Rig rig = knownRoomWithWalker(ep, true);
    rig.run(kWalkDuration);
    BOOST_TEST(rig.explorer->complete());
    BOOST_TEST(rig.sim->monitor().dynamicCollisions() == 0);
}

// ---------------------------------------------------------------------------------------------
// 4. PeopleTracker: stale growth, reset by a fresh detection, timeout.

namespace
{
    DynamicObstacle detection(int id, double stamp, const Vec3 &position = Vec3(1, 2, 0.9))
    {
        DynamicObstacle d;
        d.id = id;
        d.position = position;
        d.velocity = Vec3(0.5, 0, 0);
        d.size = Vec3(0.5, 0.6, 1.8);
        d.stamp = stamp;
        return d;
    }
}  // namespace

BOOST_AUTO_TEST_CASE(tracker_turns_an_unseen_person_into_a_growing_box_up_to_the_cap)
{
    exploration::PeopleTrackerParams p;
    p.staleAfter = 0.3;
    p.staleGrowth = 0.1;
    p.maxStaleGrowth = 0.4;
    p.trackTimeout = 5.0;
    exploration::PeopleTracker tracker(p);
    tracker.update({detection(7, 1.0)}, 1.0);
    BOOST_REQUIRE(tracker.people().size() == 1u);
    BOOST_TEST(tracker.people()[0].size.isApprox(Vec3(0.5, 0.6, 1.8)));

    // 0.2 s unseen is still in view: constant velocity, box unchanged.
    tracker.update({}, 1.2);
    BOOST_REQUIRE(tracker.people().size() == 1u);
    BOOST_TEST(tracker.people()[0].predict(1.2).isApprox(Vec3(1.1, 2, 0.9)));
    BOOST_TEST(tracker.people()[0].halfExtentsAt(1.2).isApprox(Vec3(0.25, 0.3, 0.9)));

    // 0.5 s unseen: a box at the last detection, growing at |v| + 0.1 along x (0.6 m/s) and
    // 0.1 m/s along y, not in height.
    tracker.update({}, 1.5);
    BOOST_REQUIRE(tracker.people().size() == 1u);
    const DynamicObstacle &o = tracker.people()[0];
    BOOST_TEST(o.predict(1.5).isApprox(Vec3(1, 2, 0.9)));
    BOOST_TEST(o.predict(3.0).isApprox(Vec3(1, 2, 0.9)));
    const Vec3 h = o.halfExtentsAt(1.5);
    BOOST_TEST(h.x() == 0.25 + 0.6 * 0.5, boost::test_tools::tolerance(1e-9));
    BOOST_TEST(h.y() == 0.3 + 0.1 * 0.5, boost::test_tools::tolerance(1e-9));
    BOOST_TEST(h.z() == 0.9, boost::test_tools::tolerance(1e-9));
    // The check's prediction keeps growing into the future, up to the cap (0.4 m per side).
    BOOST_TEST(o.halfExtentsAt(4.0).isApprox(Vec3(0.25 + 0.4, 0.3 + 0.3, 0.9)));
    BOOST_TEST(o.halfExtentsAt(9.0).isApprox(Vec3(0.25 + 0.4, 0.3 + 0.4, 0.9)));
    // The map mask is the person's own box at the constant-velocity prediction (x = 1.25 at
    // t = 1.5), not the grown one: a reachable set metres wide would keep whole regions unmapped.
    BOOST_TEST(tracker.isOnPerson(Vec3(1.25 + 0.25 + p.mapMaskMargin - 0.02, 2, 0.9), 1.5));
    BOOST_TEST(!tracker.isOnPerson(Vec3(1.25 + 0.25 + p.mapMaskMargin + 0.02, 2, 0.9), 1.5));
    BOOST_TEST(!tracker.isOnPerson(Vec3(1 - 0.55 - p.mapMaskMargin + 0.02, 2, 0.9), 1.5));
}

BOOST_AUTO_TEST_CASE(tracker_keeps_a_person_who_turned_out_of_view_inside_its_box)
{
    // A person walks +x at 0.5 m/s, leaves the view at t = 1 (x = 1.5), turns at x = 1.75 at
    // t = 1.5 and walks back. Constant velocity would put it at x = 2.5 at t = 3 (true: 1.0).
    const auto truth = [](double t) { return t <= 1.5 ? 1.0 + 0.5 * t : 2.5 - 0.5 * t; };
    exploration::PeopleTracker tracker;
    for (double t = 0.0; t <= 1.0 + 1e-9; t += 0.1)
        tracker.update({detection(4, t, Vec3(truth(t), 2, 0.9))}, t);
    for (double t = 1.1; t <= 3.0 + 1e-9; t += 0.1)
    {
        tracker.update({}, t);
        BOOST_REQUIRE(tracker.people().size() == 1u);
        const Box3 box = tracker.people()[0].boxAt(t);
        BOOST_TEST(box.contains(Vec3(truth(t), 2, 0.9)), "t = " << t);
        // A robot hovering in the person's way at its true position conflicts with the track.
        const auto hover = trajectory::Trajectory::fromWaypoints(
            {Vec3(truth(t), 2, 1.2), Vec3(truth(t) + 0.01, 2, 1.2)}, {0, 0}, 0.0, t);
        BOOST_TEST(tracker.conflicts(hover, t), "t = " << t);
    }
}

BOOST_AUTO_TEST_CASE(tracker_defaults_keep_a_walker_who_walks_on_inside_its_box_until_its_cap)
{
    // With the default parameters a 0.5 m/s walker that leaves the view and walks straight on
    // stays inside its out-of-view box until the box reaches its 3 m cap (0.7 m/s growth: the
    // 1.5 m cap of earlier sessions let it out after ~2 s, floorplan2_dynamic_5 seeds 3 and 5);
    // the box then stays at the cap, around where the walker was last seen (a pacing walker turns
    // back into it), until the track times out.
    exploration::PeopleTracker tracker;
    const exploration::PeopleTrackerParams &p = tracker.params();
    const double walker = 0.5, halfLength = 0.25;
    // The walker's centre is inside while 0.5 t < 0.25 + 3 (the capped box's half length).
    const double inside = (p.maxStaleGrowth + halfLength) / walker;
    BOOST_TEST(inside > 6.0);
    BOOST_TEST(p.trackTimeout > inside);
    tracker.update({detection(5, 0.0)}, 0.0);  // at x = 1 walking +x
    for (double t = 0.1; t < p.trackTimeout; t += 0.1)
    {
        tracker.update({}, t);
        BOOST_REQUIRE(tracker.people().size() == 1u);
        const Box3 box = tracker.people()[0].boxAt(t);
        if (t < inside - 0.05)
            BOOST_TEST(box.contains(Vec3(1.0 + walker * t, 2, 0.9)), "t = " << t);
        if (t > (p.maxStaleGrowth / (walker + p.staleGrowth)) + 0.05)  // at the cap
            BOOST_TEST(box.sizes().x() == 2.0 * (halfLength + p.maxStaleGrowth),
                       boost::test_tools::tolerance(1e-9));
    }
    tracker.update({}, p.trackTimeout + 0.1);
    BOOST_TEST(tracker.people().empty());
}

BOOST_AUTO_TEST_CASE(tracker_in_view_holds_the_people_not_grown)
{
    exploration::PeopleTracker tracker;
    tracker.update({detection(3, 0.0), detection(4, 0.0, Vec3(4, 2, 0.9))}, 0.0);
    BOOST_TEST(tracker.inView().size() == 2u);
    tracker.update({detection(4, 0.6, Vec3(4.3, 2, 0.9))}, 0.6);  // 3 out of view since 0.3 s
    BOOST_REQUIRE(tracker.people().size() == 2u);
    BOOST_REQUIRE(tracker.inView().size() == 1u);
    BOOST_TEST(tracker.inView()[0].id == 4);
    BOOST_TEST(tracker.inView()[0].spread.isZero());
    BOOST_TEST(tracker.inView()[0].velocity.isApprox(Vec3(0.5, 0, 0)));
}

BOOST_AUTO_TEST_CASE(tracker_fresh_detection_resets_the_growth)
{
    exploration::PeopleTracker tracker;
    tracker.update({detection(3, 0.0)}, 0.0);
    tracker.update({}, 0.6);
    BOOST_REQUIRE(tracker.people().size() == 1u);
    BOOST_TEST(tracker.people()[0].halfExtentsAt(0.6).x() > 0.25 + 1e-6);
    tracker.update({detection(3, 0.6, Vec3(1.3, 2, 0.9))}, 0.6);
    BOOST_REQUIRE(tracker.people().size() == 1u);
    BOOST_TEST(tracker.people()[0].halfExtentsAt(2.0).isApprox(Vec3(0.25, 0.3, 0.9)));
    BOOST_TEST(tracker.people()[0].position.isApprox(Vec3(1.3, 2, 0.9)));
    BOOST_TEST(tracker.people()[0].velocity.isApprox(Vec3(0.5, 0, 0)));
    // An older detection of the same track does not replace the newer one.
    tracker.update({detection(3, 0.2, Vec3(9, 9, 0.9))}, 0.6);
    BOOST_REQUIRE(tracker.people().size() == 1u);
    BOOST_TEST(tracker.people()[0].position.isApprox(Vec3(1.3, 2, 0.9)));
}

BOOST_AUTO_TEST_CASE(tracker_drops_tracks_older_than_the_timeout)
{
    exploration::PeopleTrackerParams p;
    p.trackTimeout = 1.5;
    exploration::PeopleTracker tracker(p);
    tracker.update({detection(1, 0.0), detection(2, 1.0, Vec3(3, 2, 0.9))}, 1.0);
    BOOST_TEST(tracker.people().size() == 2u);
    tracker.update({}, 1.4);  // both within the timeout
    BOOST_TEST(tracker.people().size() == 2u);
    tracker.update({}, 1.6);  // track 1 unseen 1.6 s > 1.5 s
    BOOST_REQUIRE(tracker.people().size() == 1u);
    BOOST_TEST(tracker.people()[0].id == 2);
    tracker.update({}, 2.6);  // track 2 unseen 1.6 s
    BOOST_TEST(tracker.empty());
    BOOST_TEST(tracker.blockedPoints(2.6).empty());
}

BOOST_AUTO_TEST_CASE(tracker_refuses_a_goal_a_person_walks_into_just_after_arrival)
{
    // A person at x = -1 walks +x at 0.5 m/s; the robot flies 1 m in -y to (1, 2), arriving at
    // t = 2 s, when the person is still 1 m short of it (box gap 0.5 m, clear). Hovering there
    // it is within the 0.1 m check margin from t = 2.8 s and touched at t = 3 s: the hover after
    // arrival (arrivalHold) is checked too.
    exploration::PeopleTrackerParams p;
    p.check.prediction.horizon = 4.0;
    const auto flight =
        trajectory::Trajectory::fromWaypoints({Vec3(1, 3, 0.9), Vec3(1, 2, 0.9)}, {0, 0}, 0.0, 0.0);
    BOOST_REQUIRE(std::abs(flight.duration() - 2.0) < 1e-6);
    const auto verdict = [&](double hold)
    {
        p.arrivalHold = hold;
        exploration::PeopleTracker tracker(p);
        tracker.update({detection(1, 0.0, Vec3(-1, 2, 0.9))}, 0.0);
        return tracker.conflicts(flight, 0.0);
    };
    BOOST_TEST(!verdict(0.0));  // the flight alone is clear
    BOOST_TEST(!verdict(0.5));  // at 2.5 s the person is 0.75 m away in x (gap 0.25 m > 0.1)
    BOOST_TEST(verdict(1.0));   // at 3.0 s it is 0.5 m away: the boxes touch
    p.arrivalHold = 10.5;
    BOOST_CHECK_THROW(exploration::PeopleTracker{p}, InvalidInput);
}

// floorplan2_dynamic_5 seed 5: a goal on a pacing walker's line 7 m ahead of it, reached 14 s
// later, just as the walker got there (the hard check predicts 2 s).
BOOST_AUTO_TEST_CASE(tracker_refuses_a_goal_a_walker_reaches_by_the_robots_arrival)
{
    DynamicObstacle walker = detection(2, 10.0, Vec3(7, 8, 0.9));
    walker.velocity = Vec3(0, -0.5, 0);
    walker.size = Vec3(0.5, 0.5, 1.8);
    exploration::PeopleTrackerParams p;
    const auto inWay = [&](const Vec3 &goal, double arrival)
    {
        exploration::PeopleTracker tracker(p);
        tracker.update({walker}, 10.0);
        return tracker.inWayAtArrival(goal, arrival);
    };
    const Vec3 goal(7.3, 0.8, 1.5);
    BOOST_TEST(inWay(goal, 24.4));   // the walker is at y = 0.8 at 24.4 s
    BOOST_TEST(!inWay(goal, 12.0));  // at 12 s it is at y = 7: 6 m away
    // Beside its line: within the boxes' half widths (0.25 + 0.25 m) + margin 0.1 m, or not.
    BOOST_TEST(inWay(Vec3(7 + 0.55, 0.8, 1.5), 24.4));
    BOOST_TEST(!inWay(Vec3(7 + 0.65, 0.8, 1.5), 24.4));
    // Above its head (robot box bottom 2.2 - 0.15 > 1.8 + margin).
    BOOST_TEST(!inWay(Vec3(7.3, 0.8, 2.2), 24.4));
    // Beyond the horizon no claim is made: at 32 s the walker is at y = -3 (22 s on).
    const Vec3 far(7.0, -3.0, 1.5);
    BOOST_TEST(!inWay(far, 32.0));
    p.arrivalHorizon = 30.0;
    BOOST_TEST(inWay(far, 32.0));
    p.arrivalHorizon = 0.0;  // off
    BOOST_TEST(!inWay(goal, 24.4));
    p.arrivalHorizon = 61.0;
    BOOST_CHECK_THROW(exploration::PeopleTracker{p}, InvalidInput);
}

// ---------------------------------------------------------------------------------------------
// 5. A side-step started in flight brakes first (corridor_dynamic_9, tour and hire-uniform: a
// side-step built from rest at the robot's position while it flew at 0.9 m/s overshot by the
// braking distance, unchecked, and met a box's corner).

BOOST_AUTO_TEST_CASE(a_side_step_started_in_flight_starts_at_the_robots_velocity)
{
    sim::World w = walledWorld("corridor", Vec3(12, 3, 2.5));
    w.start = Vec3(1.5, 1.5, 1.0);
    w.startYaw = 0.0;
    // At 1.5 m/s the walker meets the robot while it flies its first goals (at 1 m/s it came
    // when the robot hovered at one, and every side-step started from rest).
    w.people.push_back(walking("oncoming", Vec3(9.0, 1.5, 0.0), Vec3(0.5, 1.5, 0.0), 1.5));
    ExplorerParams ep;
    ep.initialSpin = false;
    // The scenario needs the robot flying into the walker's way; re-selection that avoids where
    // the refused paths met the walker routes it away before any side-step is needed.
    ep.avoidConflictPoints = false;
    // The start is 1.5 m from every wall, so a take-off box of 0.6 m half side is true here; it
    // gets the robot flying (toward the walker) before the first frames have mapped its room.
    ep.takeoffClearance = Vec3(0.6, 0.6, 0.4);
    // The planner with the bare box: with robot.planning_margin's roadmap it routed the robot
    // over the walker's head, and no side-step came in flight.
    validity::CollisionBox bare;
    bare.planningMargin = 0.0;
    // And the tour alone: with the goals within tour_local_radius of the start taken first, the
    // robot was not flying at the walker when it came, and no side-step was needed at all.
    Rig rig(w, ep, nullptr, bare, {{"tour_local_radius", "0"}});
    int escapes = 0, inFlight = 0;
    double worstMismatch = 0.0;
    rig.run(12.0,
            [&](double t, const ReferenceState &ref)
            {
                if (rig.explorer->escapes() == escapes)
                    return;
                escapes = rig.explorer->escapes();
                const Vec3 v = rig.sim->uav().velocity();
                BOOST_TEST_MESSAGE("escape at " << t << ": robot velocity " << v.transpose()
                                                << ", reference velocity "
                                                << ref.velocity.transpose());
                if (v.norm() > 0.3)
                {
                    ++inFlight;
                    worstMismatch = std::max(worstMismatch, (ref.velocity - v).norm());
                }
            });
    BOOST_TEST(rig.sawPeople);
    BOOST_TEST(inFlight > 0);
    // The side-step's reference starts where the robot is going, not at rest.
    BOOST_TEST(worstMismatch < 0.1);
    BOOST_TEST(rig.sim->monitor().staticCollisions() == 0);
    BOOST_TEST(rig.sim->monitor().dynamicCollisions() == 0);
}
