// OccupancyMap queries that planners call per node and per edge (paper Alg. 1 validity checks)
// on a partly known room map: the robot box at free positions, 1.5 m swept boxes (d_max,
// DESIGN.md §4) and the distance field.
#include <benchmark/benchmark.h>

#include <random>

#include "map_bench_scene.h"

namespace
{
    using namespace hire;

    constexpr int kQueries = 4096;
    constexpr double kEdge = 1.5;  ///< d_max, the longest roadmap edge (m)

    /// The room seen from 16 viewpoints: known near the circle, unknown in occluded corners.
    const OccupancyMap &roomMap()
    {
        static const std::unique_ptr<OccupancyMap> map = []
        {
            auto m = std::make_unique<OccupancyMap>();
            const CameraIntrinsics k =
                CameraIntrinsics::fromFov(96, 64, bench::kHfov, bench::kVfov);
            for (const auto &f : bench::RoomScene().frames(k, 16, 3))
                m->insertDepthImage(f.image, k, f.pose, bench::kMinRange, bench::kMaxRange);
            return m;
        }();
        return *map;
    }

    Vec3 randomPoint(std::mt19937_64 &rng)
    {
        std::uniform_real_distribution<double> ux(-6, 6), uy(-5, 5), uz(0.2, 2.8);
        return Vec3(ux(rng), uy(rng), uz(rng));
    }

    /// Robot-box centres that are free (unknown blocks): every query scans the whole box.
    std::vector<Vec3> freePositions(const OccupancyMap &m)
    {
        std::mt19937_64 rng(4);
        std::vector<Vec3> out;
        while (out.size() < std::size_t(kQueries))
        {
            const Vec3 p = randomPoint(rng);
            if (m.isBoxFree(p, bench::robotHalfExtents(), UnknownPolicy::Occupied))
                out.push_back(p);
        }
        return out;
    }

    void BM_IsBoxFreeRobotAtFreePositions(benchmark::State &state)
    {
        const OccupancyMap &m = roomMap();
        const auto pts = freePositions(m);
        std::size_t i = 0;
        for (auto _ : state)
            benchmark::DoNotOptimize(m.isBoxFree(pts[i++ % pts.size()], bench::robotHalfExtents(),
                                                 UnknownPolicy::Occupied));
        state.counters["known_m3"] = m.exploredVolume(m.bounds());
    }

    void BM_IsBoxFreeRobotAtRandomPositions(benchmark::State &state)
    {
        const OccupancyMap &m = roomMap();
        std::mt19937_64 rng(5);
        std::vector<Vec3> pts;
        for (int j = 0; j < kQueries; ++j)
            pts.push_back(randomPoint(rng));
        std::size_t i = 0, free = 0;
        for (auto _ : state)
            free += m.isBoxFree(pts[i++ % pts.size()], bench::robotHalfExtents(),
                                UnknownPolicy::Occupied);
        state.counters["free_fraction"] = double(free) / double(state.iterations());
    }

    void BM_IsSegmentFree1p5m(benchmark::State &state)
    {
        const OccupancyMap &m = roomMap();
        const auto starts = freePositions(m);
        std::mt19937_64 rng(6);
        std::normal_distribution<double> g(0.0, 1.0);
        std::vector<std::pair<Vec3, Vec3>> segs;
        for (const Vec3 &a : starts)
        {
            Vec3 d(g(rng), g(rng), 0.3 * g(rng));
            segs.emplace_back(a, a + d.normalized() * kEdge);
        }
        std::size_t i = 0, free = 0;
        for (auto _ : state)
        {
            const auto &s = segs[i++ % segs.size()];
            free += m.isSegmentFree(s.first, s.second, bench::robotHalfExtents(),
                                    UnknownPolicy::Occupied);
        }
        state.counters["free_fraction"] = double(free) / double(state.iterations());
    }

    /// Only edges whose whole sweep is free: the full cost, no early exit.
    void BM_IsSegmentFree1p5mFreeEdges(benchmark::State &state)
    {
        const OccupancyMap &m = roomMap();
        const auto starts = freePositions(m);
        std::mt19937_64 rng(7);
        std::normal_distribution<double> g(0.0, 1.0);
        std::vector<std::pair<Vec3, Vec3>> segs;
        for (std::size_t j = 0; segs.size() < std::size_t(kQueries) / 4; ++j)
        {
            const Vec3 &a = starts[j % starts.size()];
            const Vec3 b = a + Vec3(g(rng), g(rng), 0.3 * g(rng)).normalized() * kEdge;
            if (m.isSegmentFree(a, b, bench::robotHalfExtents(), UnknownPolicy::Occupied))
                segs.emplace_back(a, b);
        }
        std::size_t i = 0;
        for (auto _ : state)
        {
            const auto &s = segs[i++ % segs.size()];
            benchmark::DoNotOptimize(m.isSegmentFree(s.first, s.second, bench::robotHalfExtents(),
                                                     UnknownPolicy::Occupied));
        }
    }

    void BM_Distance(benchmark::State &state)
    {
        const OccupancyMap &m = roomMap();
        std::mt19937_64 rng(8);
        std::vector<Vec3> pts;
        for (int j = 0; j < kQueries; ++j)
            pts.push_back(randomPoint(rng));
        std::size_t i = 0;
        for (auto _ : state)
            benchmark::DoNotOptimize(m.distance(pts[i++ % pts.size()]));
    }

    void BM_State(benchmark::State &state)
    {
        const OccupancyMap &m = roomMap();
        std::mt19937_64 rng(9);
        std::vector<Vec3> pts;
        for (int j = 0; j < kQueries; ++j)
            pts.push_back(randomPoint(rng));
        std::size_t i = 0;
        for (auto _ : state)
            benchmark::DoNotOptimize(m.state(pts[i++ % pts.size()]));
    }
}  // namespace

BENCHMARK(BM_IsBoxFreeRobotAtFreePositions);
BENCHMARK(BM_IsBoxFreeRobotAtRandomPositions);
BENCHMARK(BM_IsSegmentFree1p5m);
BENCHMARK(BM_IsSegmentFree1p5mFreeEdges);
BENCHMARK(BM_Distance);
BENCHMARK(BM_State);
BENCHMARK_MAIN();
