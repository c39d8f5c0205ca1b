// Straight-line shortcuts of a path (PathShortcut.h), worked out by hand, and HIRE's published
// path with and without them (HIREParams::pathShortcut).
#define BOOST_TEST_MODULE PathShortcut
#include <ompl/geometric/PathGeometric.h>
#include <boost/test/unit_test.hpp>

#include "PlannerTestWorld.h"

#include <cmath>
#include <set>
#include <utility>

#include "hire/planners/PathShortcut.h"
#include "hire/planners/hire/HIRE.h"
#include "hire/spaces/PositionYawStateSpace.h"

using namespace hire;
using planners::HIRE;
using spaces::PositionYawStateSpace;

namespace
{
    std::vector<std::size_t> keptWith(std::size_t count,
                                      const std::set<std::pair<std::size_t, std::size_t>> &ok)
    {
        return planners::shortcutPath(count,
                                      [&](std::size_t i, std::size_t k) {
                                          return ok.count({i, k}) > 0;
                                      });
    }

    double length(const ompl::geometric::PathGeometric &path)
    {
        double sum = 0.0;
        for (std::size_t k = 1; k < path.getStateCount(); ++k)
            sum += (PositionYawStateSpace::position(path.getState(k)) -
                    PositionYawStateSpace::position(path.getState(k - 1)))
                       .norm();
        return sum;
    }
}  // namespace

BOOST_AUTO_TEST_CASE(the_farthest_passing_point_is_kept_next)
{
    using V = std::vector<std::size_t>;
    BOOST_TEST(keptWith(0, {}).empty());
    BOOST_TEST(keptWith(1, {}) == V({0}));
    BOOST_TEST(keptWith(2, {}) == V({0, 1}));
    // Six points: 0-2 passes, 0-3 fails, so 2 is next; from 2, 2-4 and 2-5 pass: 5.
    BOOST_TEST(keptWith(6, {{0, 2}, {2, 4}, {2, 5}}) == V({0, 2, 5}));
    // The search from a point stops at the first failure: 0-2 fails, 0-3 would pass but is not
    // tried, so 1 is next; from 1 nothing passes (1-3 fails): 2, then 2-4 passes and 2-5 does not.
    BOOST_TEST(keptWith(6, {{0, 3}, {2, 4}}) == V({0, 1, 2, 4, 5}));
    // Nothing passes: every point kept.
    BOOST_TEST(keptWith(4, {}) == V({0, 1, 2, 3}));
}

BOOST_AUTO_TEST_CASE(long_segments_are_split_evenly_into_the_fewest_pieces)
{
    // 3.2 m at 1.5 m: ceil(2.13) = 3 pieces of 1.0667 m; 3.0 m exactly: 2 pieces; 1 m: kept.
    const std::vector<Vec3> out = planners::splitLongSegments(
        {Vec3(0, 0, 1), Vec3(3.2, 0, 1), Vec3(3.2, 3, 1), Vec3(3.2, 4, 1)}, 1.5);
    BOOST_REQUIRE(out.size() == 7u);
    BOOST_TEST((out[1] - Vec3(3.2 / 3, 0, 1)).norm() < 1e-12);
    BOOST_TEST((out[3] - Vec3(3.2, 0, 1)).norm() < 1e-12);
    BOOST_TEST((out[4] - Vec3(3.2, 1.5, 1)).norm() < 1e-12);
    BOOST_TEST((out[6] - Vec3(3.2, 4, 1)).norm() < 1e-12);
    BOOST_TEST(planners::splitLongSegments({}, 1.0).empty());
}

BOOST_AUTO_TEST_CASE(clearance_is_sampled_with_half_a_step_of_slack)
{
    // The distance to the wall x = 0.
    auto clearance = [](const Vec3 &p) { return p.x(); };
    // Parallel to the wall at 1 m: 1 m everywhere.
    BOOST_TEST(planners::keepsClearance(Vec3(1, 0, 0), Vec3(1, 5, 0), 1.0, 0.1, clearance));
    // 1.04 m wanted: 1.0 >= 1.04 - 0.05 passes; 1.06 m wanted does not.
    BOOST_TEST(planners::keepsClearance(Vec3(1, 0, 0), Vec3(1, 5, 0), 1.04, 0.1, clearance));
    BOOST_TEST(!planners::keepsClearance(Vec3(1, 0, 0), Vec3(1, 5, 0), 1.06, 0.1, clearance));
    // Towards the wall: the end sample (0.3 m) fails 1 m, though the start has it.
    BOOST_TEST(!planners::keepsClearance(Vec3(1, 0, 0), Vec3(0.3, 5, 0), 1.0, 0.1, clearance));
}

namespace
{
    /// 14 x 6 x 3 m: known free for x < 7 with a wall across y < 3 at x = 3..3.5, unknown
    /// beyond: the way to the unknown bends round the wall's end.
    struct World : test::PlannerTestWorld<HIRE>
    {
        World(bool shortcut, int seed)
        {
            makeMap(Box3(Vec3(0, 0, 0), Vec3(14, 6, 3)), Box3(Vec3(0, 0, 0), Vec3(7, 6, 3)));
            map->setBox(Box3(Vec3(3, 0, 0), Vec3(3.5, 3, 3)), VoxelState::Occupied);
            map->takeChanges();
            makeSpace();
            auto p = std::make_shared<HIRE>(si, map);
            p->hireParams().pathShortcut = shortcut;
            p->hireParams().seed = seed;  // before attach(): setup() seeds the sampler
            attach(p, Vec3(1, 1, 1.2), 50.0);
        }
    };
}  // namespace

BOOST_AUTO_TEST_CASE(hire_flies_checked_shortcuts_no_longer_than_its_nodes)
{
    int shorter = 0;
    for (int seed = 1; seed <= 5; ++seed)
    {
        World plain(false, seed), cut(true, seed);
        for (World *w : {&plain, &cut})
            for (int i = 0; i < 2; ++i)
            {
                const auto st = w->planner->solve(test::kIterationBudget);
                BOOST_REQUIRE_MESSAGE(st == ompl::base::PlannerStatus::EXACT_SOLUTION,
                                      "seed " << seed << ": " << st.asString());
            }
        const auto &a = *plain.pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>();
        const auto &b = *cut.pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>();
        // The same roadmap and choice (the shortcut changes only what is published).
        BOOST_TEST(plain.planner->lastPathNodes() == cut.planner->lastPathNodes());
        const HIRE &h = *cut.planner;
        BOOST_REQUIRE(a.getStateCount() == h.lastPathNodes().size());
        // Same ends, the goal's yaw kept; no longer; every segment checked and within d_max.
        const std::size_t n = b.getStateCount();
        BOOST_TEST((PositionYawStateSpace::position(b.getState(0)) -
                    PositionYawStateSpace::position(a.getState(0)))
                       .norm() < 1e-12);
        BOOST_TEST((PositionYawStateSpace::position(b.getState(n - 1)) -
                    PositionYawStateSpace::position(a.getState(a.getStateCount() - 1)))
                       .norm() < 1e-12);
        BOOST_TEST(PositionYawStateSpace::yaw(b.getState(n - 1)) ==
                   PositionYawStateSpace::yaw(a.getState(a.getStateCount() - 1)));
        BOOST_TEST(length(b) <= length(a) + 1e-9, "seed " << seed);
        BOOST_TEST_MESSAGE("seed " << seed << ": " << a.getStateCount() << " nodes " << length(a)
                                   << " m, shortcut " << n << " points " << length(b) << " m");
        shorter += length(b) < length(a) - 0.05 ? 1 : 0;
        for (std::size_t k = 1; k < n; ++k)
        {
            const Vec3 p = PositionYawStateSpace::position(b.getState(k - 1));
            const Vec3 q = PositionYawStateSpace::position(b.getState(k));
            BOOST_TEST((q - p).norm() <= h.hireParams().maxEdgeLength + 1e-9);
            BOOST_TEST(cut.edgeFree(p, q));
            // Looking along the segment flown next.
            BOOST_TEST(std::abs(std::remainder(PositionYawStateSpace::yaw(b.getState(k - 1)) -
                                                   std::atan2(q.y() - p.y(), q.x() - p.x()),
                                               2 * M_PI)) < 1e-9);
        }
    }
    BOOST_TEST(shorter >= 3);  // the roadmap's zigzag is cut in most
}
