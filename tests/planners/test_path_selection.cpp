#define BOOST_TEST_MODULE PathSelection
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <vector>

#include "hire/planners/hire/PathSelector.h"

using namespace hire;
using namespace hire::planners;

namespace
{
    /// Sets yaw-independent gains, best view at yaw 0.
    void setGains(Roadmap &rm, const std::vector<double> &gains)
    {
        for (std::size_t i = 0; i < gains.size(); ++i)
        {
            rm.node(i).bestGain = gains[i];
            rm.node(i).bestYaw = 0.0;
        }
    }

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
            setGains(rm, {0, 100, 300, 250});
            rm.node(d).bestYaw = M_PI / 2;  // D's best view faces +y
        }
        double gain(std::size_t i, double) const { return rm.node(i).bestGain; }
        Roadmap rm;
        std::size_t s, b, c, d;
    };

    /// A line: L at x = -1, start S at 0, R1 at 2, R2 at 4 (edges S-L, S-R1, R1-R2). Gains L 100,
    /// R1 300, R2 200; L's best view faces -x, along the way there; the robot faces +x.
    struct Line
    {
        Line()
        {
            s = rm.addNode(Vec3(0, 0, 1));
            l = rm.addNode(Vec3(-1, 0, 1));
            r1 = rm.addNode(Vec3(2, 0, 1));
            r2 = rm.addNode(Vec3(4, 0, 1));
            rm.addEdge(s, l);
            rm.addEdge(s, r1);
            rm.addEdge(r1, r2);
            setGains(rm, {0, 100, 300, 200});
            rm.node(l).bestYaw = M_PI;
        }
        Roadmap rm;
        std::size_t s, l, r1, r2;
    };

    /// The paper's Alg. 2 (no near candidates) at this roadmap's scale: its gains are 100-300
    /// voxels, below the default threshold (kDefaultMinInformationGain), so the threshold is 50.
    /// With the tour order switched on, the tour alone (no local goals first: this roadmap's
    /// metres are few, tour_local_radius has its own case).
    PathSelectionParams handParams()
    {
        PathSelectionParams p;
        p.minInformationGain = 50;
        p.nearCandidates = 0;
        p.tourOrder = false;
        p.tourLocalRadius = 0.0;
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

namespace
{
    /// Start S at the origin facing +x; a chain of 20 gainless 1 m steps to F (300 voxels) along
    /// +x; N (100 voxels, below alpha * 300) 1 m along +x from S on a side branch; M (80 voxels)
    /// 2 m from S behind N.
    struct FarAndNear
    {
        FarAndNear()
        {
            s = rm.addNode(Vec3(0, 0, 1));
            std::size_t prev = s;
            for (int k = 1; k <= 20; ++k)
            {
                const std::size_t c = rm.addNode(Vec3(k, 0.5, 1));
                rm.addEdge(prev, c);
                prev = c;
            }
            f = prev;
            n = rm.addNode(Vec3(1, -0.5, 1));
            m = rm.addNode(Vec3(2, -0.5, 1));
            rm.addEdge(s, n);
            rm.addEdge(n, m);
            rm.node(f).bestGain = 300;
            rm.node(n).bestGain = 100;
            rm.node(m).bestGain = 80;
        }
        Roadmap rm;
        std::size_t s, f, n, m;
    };
}  // namespace

BOOST_AUTO_TEST_CASE(near_candidates_score_the_nearest_goals_whatever_their_gain)
{
    FarAndNear w;
    auto gainAt = [&w](std::size_t i, double) { return w.rm.node(i).bestGain; };
    PathSelectionParams p = handParams();
    // The paper's Alg. 2: only F passes alpha * IG_max; the robot crosses 20 m for it.
    PathSelector paper(p);
    auto best = paper.select(w.rm, w.s, 0.0, {}, {}, gainAt, nullptr);
    BOOST_REQUIRE(best);
    BOOST_TEST(best->nodes.back() == w.f);
    BOOST_TEST(paper.lastCandidates() == 1);

    // One near candidate: N, about 1.1 m away (100 / 1.1 s), beats F (300 / 20 s).
    p.nearCandidates = 1;
    PathSelector near(p);
    best = near.select(w.rm, w.s, 0.0, {}, {}, gainAt, nullptr);
    BOOST_REQUIRE(best);
    BOOST_TEST(best->nodes.back() == w.n);
    BOOST_TEST(near.lastCandidates() == 2);

    // N's stored gain is stale and falls below the minimum when refreshed: the next nearest
    // eligible goal, M, takes its place.
    auto refresh = [&w](std::size_t i)
    {
        if (i != w.n || w.rm.node(i).bestGain < 100)
            return false;
        w.rm.node(i).bestGain = 10;
        return true;
    };
    best = near.select(w.rm, w.s, 0.0, {}, {}, gainAt, refresh);
    BOOST_REQUIRE(best);
    BOOST_TEST(best->nodes.back() == w.m);
    BOOST_TEST(near.lastCandidates() == 2);
}

BOOST_AUTO_TEST_CASE(waypoint_gain_weight_scales_the_waypoints_terms_of_eq_3)
{
    Hand h;
    auto gainAt = [&h](std::size_t i, double y) { return h.gain(i, y); };
    std::vector<double> yaws;
    for (double w : {0.0, 0.5, 1.0})
    {
        PathSelectionParams p = handParams();
        p.waypointGainWeight = w;
        // Facing +x, S (0) and B (100) are waypoints, C (300) the goal, 2 s of flight.
        BOOST_TEST(std::abs(PathSelector(p).score(h.rm, {h.s, h.b, h.c}, 0.0, gainAt, yaws) -
                            (w * 100.0 + 300.0) / 2.0) < 1e-9);
    }
    // B nearly as informative as C: the paper's sum flies past B to C ((290 + 300) / 2 s = 295
    // against 290 / 1 s); counting the goal's gain alone stops at B (300 / 2 s = 150).
    h.rm.node(h.b).bestGain = 290;
    PathSelectionParams p = handParams();
    auto best = PathSelector(p).select(h.rm, h.s, 0.0, {}, {}, gainAt, nullptr);
    BOOST_REQUIRE(best);
    BOOST_TEST((best->nodes == std::vector<std::size_t>{h.s, h.b, h.c}));
    p.waypointGainWeight = 0.0;
    best = PathSelector(p).select(h.rm, h.s, 0.0, {}, {}, gainAt, nullptr);
    BOOST_REQUIRE(best);
    BOOST_TEST((best->nodes == std::vector<std::size_t>{h.s, h.b}));
    BOOST_TEST(std::abs(best->score - 290.0) < 1e-9);
}

BOOST_AUTO_TEST_CASE(tour_order_takes_the_first_region_of_the_shortest_tour)
{
    Line line;
    Roadmap &rm = line.rm;
    const std::size_t s = line.s, l = line.l, r1 = line.r1;
    auto gainAt = [&rm](std::size_t i, double) { return rm.node(i).bestGain; };

    // By rate: R1 (0 + 300) / 2 s = 150 beats R2 (0 + 300 + 200) / 4 s = 125; L (100 < 0.5 *
    // 300) is no candidate. Without the tour order (handParams) the rate decides.
    PathSelectionParams p = handParams();
    p.tourRegionRadius = 0.5;  // each node its own region
    auto best = PathSelector(p).select(rm, s, 0.0, {}, {}, gainAt, nullptr);
    BOOST_REQUIRE(best);
    BOOST_TEST(best->nodes.back() == r1);

    // Tours from S (roadmap metres): L R1 R2 = 1 + 3 + 2 = 6; L R2 R1 = 1 + 5 + 2 = 8;
    // R1 R2 L = 2 + 2 + 5 = 9; R2 R1 L = 4 + 2 + 3 = 9; R1 L R2 = 10; R2 L R1 = 12. The best
    // starts at L, so L is the goal: behind the robot, a half turn (pi / 0.8 = 3.93 s) for
    // 100 voxels, S = 100 / 3.93 = 25.5.
    p.tourOrder = true;
    p.tourMinShare = 0.0;
    best = PathSelector(p).select(rm, s, 0.0, {}, {}, gainAt, nullptr);
    BOOST_REQUIRE(best);
    BOOST_TEST((best->nodes == std::vector<std::size_t>{s, l}));
    BOOST_TEST(std::abs(best->score - 100.0 / (M_PI / 0.8)) < 1e-9);

    // tourMinShare 0.5: L's 100 is below 0.5 * 300, so L founds no region; the tour R1 R2 (2 +
    // 2 = 4) beats R2 R1 (4 + 2 = 6), and R1 is the goal.
    p.tourMinShare = 0.5;
    best = PathSelector(p).select(rm, s, 0.0, {}, {}, gainAt, nullptr);
    BOOST_REQUIRE(best);
    BOOST_TEST(best->nodes.back() == r1);
    p.tourMinShare = 0.0;

    // One region over R1 and R2 (R2 lies 2 m from its seed R1): tours L R = 1 + 3 = 4 and
    // R L = 2 + 3 = 5, L still first. With L excluded only the R region remains, and its best
    // node by rate is R1.
    p.tourRegionRadius = 2.5;
    best = PathSelector(p).select(rm, s, 0.0, {}, {}, gainAt, nullptr);
    BOOST_REQUIRE(best);
    BOOST_TEST(best->nodes.back() == l);
    best = PathSelector(p).select(rm, s, 0.0, {l}, {}, gainAt, nullptr);
    BOOST_REQUIRE(best);
    BOOST_TEST(best->nodes.back() == r1);
}

BOOST_AUTO_TEST_CASE(tour_local_radius_takes_the_goals_near_the_robot_before_the_tour)
{
    Line line;
    Roadmap &rm = line.rm;
    const std::size_t s = line.s, l = line.l, r1 = line.r1;
    auto gainAt = [&rm](std::size_t i, double) { return rm.node(i).bestGain; };
    PathSelectionParams p = handParams();
    p.tourOrder = true;
    p.tourRegionRadius = 0.5;
    p.tourMinShare = 0.5;  // L (100 < 0.5 * 300) founds no region: the tour goes to R1
    auto best = PathSelector(p).select(rm, s, 0.0, {}, {}, gainAt, nullptr);
    BOOST_REQUIRE(best);
    BOOST_TEST(best->nodes.back() == r1);
    // Within 1.5 m along the roadmap only L: it comes first, share or not (S = 100 / 3.93).
    p.tourLocalRadius = 1.5;
    best = PathSelector(p).select(rm, s, 0.0, {}, {}, gainAt, nullptr);
    BOOST_REQUIRE(best);
    BOOST_TEST((best->nodes == std::vector<std::size_t>{s, l}));
    BOOST_TEST(std::abs(best->score - 100.0 / (M_PI / 0.8)) < 1e-9);
    // Within 2.5 m L and R1: eq. 3 chooses between them, R1 (300 / 2 s = 150 > 25.5).
    p.tourLocalRadius = 2.5;
    best = PathSelector(p).select(rm, s, 0.0, {}, {}, gainAt, nullptr);
    BOOST_REQUIRE(best);
    BOOST_TEST(best->nodes.back() == r1);
    BOOST_TEST(std::abs(best->score - 150.0) < 1e-9);
}
