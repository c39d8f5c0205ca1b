#define BOOST_TEST_MODULE PathSelection
#include <boost/test/unit_test.hpp>
#include <cmath>

#include "hire/planners/hire/PathSelector.h"

using namespace hire;
using namespace hire::planners;

namespace
{
    /// A hand-built roadmap: start S at the origin; S-B-C along +x (1 m each); S-D along +y (1 m).
    /// Gains are yaw-independent: S 0, B 100, C 300, D 250 voxels.
    struct Hand
    {
        Hand()
        {
            s = rm.addNode(Vec3(0, 0, 1));
            b = rm.addNode(Vec3(1, 0, 1));
            c = rm.addNode(Vec3(2, 0, 1));
            d = rm.addNode(Vec3(0, 1, 1));
            rm.addEdge(s, b);
            rm.addEdge(b, c);
            rm.addEdge(s, d);
            const double g[4] = {0, 100, 300, 250};
            for (std::size_t i = 0; i < 4; ++i)
            {
                rm.node(i).bestGain = g[i];
                rm.node(i).bestYaw = 0.0;
            }
            rm.node(d).bestYaw = M_PI / 2;  // D's best view faces +y
        }
        double gain(std::size_t i, double) const { return rm.node(i).bestGain; }
        Roadmap rm;
        std::size_t s, b, c, d;
    };

    /// The defaults at this roadmap's scale: its gains are 100-300 voxels, below the default
    /// threshold (kDefaultMinInformationGain), so the threshold is set to 50.
    PathSelectionParams handParams()
    {
        PathSelectionParams p;
        p.minInformationGain = 50;
        return p;
    }
}  // namespace

BOOST_AUTO_TEST_CASE(picks_the_known_best_path)
{
    Hand h;
    PathSelector sel(handParams());
    auto gainAt = [&h](std::size_t i, double y) { return h.gain(i, y); };
    // Robot faces +x. Path to C: (0 + 100 + 300) / 2 s = 200 voxel/s.
    // Path to D: a quarter turn at 0.8 rad/s (1.96 s > 1 s flight), D at its best yaw (+y): 250
    // / 1.96.
    auto best = sel.select(h.rm, h.s, 0.0, {}, {}, gainAt, nullptr);
    BOOST_REQUIRE(best);
    BOOST_TEST((best->nodes == std::vector<std::size_t>{h.s, h.b, h.c}));
    BOOST_TEST(std::abs(best->score - 200.0) < 1e-9);
    BOOST_TEST(sel.lastCandidates() == 2);  // B (100 < 0.5 * 300) is not a candidate

    // Facing +y, D costs 1 s: 250 / 1 = 250; C needs a quarter turn first: 400 / (1.96 + 1) = 135.
    best = sel.select(h.rm, h.s, M_PI / 2, {}, {}, gainAt, nullptr);
    BOOST_REQUIRE(best);
    BOOST_TEST((best->nodes == std::vector<std::size_t>{h.s, h.d}));
    BOOST_TEST(std::abs(best->score - 250.0) < 1e-9);
    // Yaws: heading of each segment, the last node at its best yaw.
    BOOST_TEST(std::abs(best->yaws[0] - M_PI / 2) < 1e-9);
    BOOST_TEST(std::abs(best->yaws[1] - M_PI / 2) < 1e-9);
}

BOOST_AUTO_TEST_CASE(excluded_nodes_are_neither_goals_nor_passed)
{
    Hand h;
    PathSelector sel(handParams());
    auto gainAt = [&h](std::size_t i, double y) { return h.gain(i, y); };
    auto best = sel.select(h.rm, h.s, 0.0, {h.b}, {}, gainAt, nullptr);  // B blocked: C unreachable
    BOOST_REQUIRE(best);
    BOOST_TEST((best->nodes == std::vector<std::size_t>{h.s, h.d}));
    best = sel.select(h.rm, h.s, 0.0, {h.b, h.d}, {}, gainAt, nullptr);
    BOOST_TEST(!best);
}

BOOST_AUTO_TEST_CASE(uninformative_and_retired_nodes_are_skipped)
{
    Hand h;
    PathSelectionParams p = handParams();
    p.minInformationGain = 260;  // only C qualifies
    PathSelector sel(p);
    auto gainAt = [&h](std::size_t i, double y) { return h.gain(i, y); };
    auto best = sel.select(h.rm, h.s, M_PI / 2, {}, {}, gainAt, nullptr);
    BOOST_REQUIRE(best);
    BOOST_TEST(best->nodes.back() == h.c);
    std::vector<unsigned> visits(4, 0);
    visits[h.c] = unsigned(p.maxGoalVisits);
    BOOST_TEST(!sel.select(h.rm, h.s, 0.0, {}, visits, gainAt, nullptr));
}

BOOST_AUTO_TEST_CASE(lazy_refresh_requeues_stale_candidates)
{
    Hand h;
    PathSelector sel(handParams());
    auto gainAt = [&h](std::size_t i, double y) { return h.gain(i, y); };
    bool refreshedC = false;
    // C's stored gain is stale: the refresh drops it to 10, so D wins even facing +x.
    auto refresh = [&](std::size_t i)
    {
        if (i != h.c || refreshedC)
            return false;
        refreshedC = true;
        h.rm.node(h.c).bestGain = 10;
        return true;
    };
    auto best = sel.select(h.rm, h.s, 0.0, {}, {}, gainAt, refresh);
    BOOST_TEST(refreshedC);
    BOOST_REQUIRE(best);
    BOOST_TEST(best->nodes.back() == h.d);
}
