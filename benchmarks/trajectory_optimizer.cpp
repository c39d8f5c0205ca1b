// One TrajectoryOptimizer::plan call (fit + L-BFGS + dense hard checks) on a realistic ~6 m,
// 5-waypoint roadmap path past static obstacles and two walking people (paper IV-D). Target:
// median <= 5 ms per call (the optimiser's default time budget). Two variants: `feasible`, where
// the crossing walker has just crossed the first leg and walks away from it, and `blocked`, where
// it is about to cross: its prediction, held after the 2 s horizon, stands on the first leg
// before the robot gets there, so no curve passes the people check (gap 0.04 m) and every round
// runs to the iteration cap. That is the cost of a failure, which sends the loop to re-selection.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <limits>

#include "hire/map/OccupancyMap.h"
#include "hire/trajectory/MapDistance.h"
#include "hire/trajectory/PeopleCheck.h"
#include "hire/trajectory/TrajectoryOptimizer.h"

using namespace hire;
using namespace hire::trajectory;

namespace
{
    /// Static boxes beside and across the path (centre, half extents).
    const std::vector<std::pair<Vec3, Vec3>> kBoxes{
        {{1.6, -0.55, 1.0}, {0.3, 0.2, 1.0}},   // pillar right of the first corner
        {{3.0, 0.85, 1.0}, {0.25, 0.25, 1.0}},  // pillar left of the middle waypoint
        {{4.4, 0.35, 0.4}, {0.4, 0.3, 0.4}},    // low crate under the third leg
        {{3.0, -1.2, 1.0}, {3.0, 0.1, 1.0}},    // wall on the right
    };

    TrajectoryProblem makeProblem(bool blocked)
    {
        TrajectoryProblem p;
        p.waypoints = {
            {0.0, 0.0, 1.0}, {1.5, 0.2, 1.0}, {3.0, 0.2, 1.2}, {4.5, 1.1, 1.2}, {5.6, 1.7, 1.0}};
        p.startVel = Vec3(0.5, 0.0, 0.0);
        DynamicObstacle crossing;  // walks across the first leg, about to or just done
        crossing.id = 1;
        crossing.position = blocked ? Vec3(1.1, -0.8, 0.9) : Vec3(1.1, 0.6, 0.9);
        crossing.velocity = Vec3(0.0, 0.5, 0.0);
        DynamicObstacle oncoming;  // walks toward the robot beside the last legs
        oncoming.id = 2;
        oncoming.position = Vec3(6.5, 2.6, 0.9);
        oncoming.velocity = Vec3(-0.5, -0.1, 0.0);
        p.people = {crossing, oncoming};
        return p;
    }

    double analyticDistance(const Vec3 &q, Vec3 *grad)
    {
        double best = std::numeric_limits<double>::infinity();
        for (const auto &[c, h] : kBoxes)
        {
            Vec3 g;
            const double d = signedDistanceToBox(q, c, h, &g);
            if (d < best)
            {
                best = d;
                if (grad)
                    *grad = g;
            }
        }
        return best;
    }

    void report(benchmark::State &state, const OptimizationResult &r)
    {
        state.counters["success"] = r.success ? 1.0 : 0.0;
        state.counters["iterations"] = r.iterations;
        state.counters["min_static_m"] = r.minStaticClearance;
        state.counters["min_people_gap_m"] = r.minPeopleGap;
        state.counters["duration_s"] = r.spline.duration();
    }
}  // namespace

static void BM_OptimizeAnalyticField(benchmark::State &state, bool blocked)
{
    TrajectoryProblem p = makeProblem(blocked);
    p.distance = analyticDistance;
    const TrajectoryOptimizer opt;
    OptimizationResult r;
    for (auto _ : state)
    {
        r = opt.plan(p);
        benchmark::DoNotOptimize(r.cost);
    }
    report(state, r);
}
BENCHMARK_CAPTURE(BM_OptimizeAnalyticField, feasible, false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_OptimizeAnalyticField, blocked, true)->Unit(benchmark::kMillisecond);

static void BM_OptimizeOccupancyMap(benchmark::State &state, bool blocked)
{
    MapParams mp;
    mp.bounds = Box3(Vec3(-2, -3, 0), Vec3(8, 4, 3));
    OccupancyMap map(mp);
    map.setBox(mp.bounds, VoxelState::Free);
    for (const auto &[c, h] : kBoxes)
        map.setBox(Box3(c - h, c + h), VoxelState::Occupied);
    TrajectoryProblem p = makeProblem(blocked);
    p.distance = mapDistanceFunction(map);
    const TrajectoryOptimizer opt;
    OptimizationResult r;
    for (auto _ : state)
    {
        r = opt.plan(p);
        benchmark::DoNotOptimize(r.cost);
    }
    report(state, r);
}
BENCHMARK_CAPTURE(BM_OptimizeOccupancyMap, feasible, false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_OptimizeOccupancyMap, blocked, true)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
