// Information gain (paper IV-C) per roadmap node: evaluate() at all 32 yaw bins, cycling over
// 32 seeded node positions in the explored part of partly explored maps (corridor 40 x 5 x 2.5 m,
// maze 40 x 40 x 2.5 m, explored by the simulator's depth images), plus the worst case (all
// unknown, nothing occludes) and the one-off table build. BM_IG_Corridor/<10 w> varies
// beamWidthVoxels = w; the map benchmarks report the measured error against bruteForce() as
// counters.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <map>
#include <memory>
#include <random>

#include "hire/map/OccupancyMap.h"
#include "hire/planners/hire/InformationGain.h"
#include "hire/sim/DepthCamera.h"
#include "hire/sim/ProceduralWorlds.h"

namespace
{
    using hire::Vec3;
    using hire::planners::InformationGain;
    using hire::planners::InformationGainParams;

    std::unique_ptr<hire::OccupancyMap> explore(const hire::sim::World &world,
                                                const std::vector<std::pair<Vec3, double>> &views)
    {
        hire::MapParams p;
        p.bounds = world.bounds;
        p.distanceField = false;
        auto map = std::make_unique<hire::OccupancyMap>(p);
        hire::sim::DepthCamera camera;
        for (const auto &[position, yaw] : views)
        {
            const Eigen::Isometry3d body =
                Eigen::Translation3d(position) * Eigen::AngleAxisd(yaw, Vec3::UnitZ());
            map->insertDepthImage(camera.render(world, 0.0, body), camera.intrinsics(),
                                  body * hire::opticalToBody(), 0.05, camera.params().range);
        }
        return map;
    }

    struct Scene
    {
        std::unique_ptr<hire::OccupancyMap> map;
        std::vector<Vec3> nodes;  ///< free positions inside the explored region
    };

    /// Seeded free positions in region (as the roadmap would hold).
    std::vector<Vec3> freeNodes(const hire::OccupancyMap &map, const hire::Box3 &region)
    {
        std::mt19937_64 rng(42);
        std::vector<Vec3> nodes;
        while (nodes.size() < 32)
        {
            Vec3 p;
            for (int k = 0; k < 3; ++k)
                p[k] =
                    std::uniform_real_distribution<double>(region.min()[k], region.max()[k])(rng);
            Eigen::Vector3i idx;
            if (map.toIndex(p, idx) && map.stateAt(idx) == hire::VoxelState::Free)
                nodes.push_back(p);
        }
        return nodes;
    }

    const Scene &corridor()
    {
        static const Scene scene = []
        {
            const hire::sim::World world = hire::sim::makeCorridorWorld({}, 1);
            std::vector<std::pair<Vec3, double>> views;
            for (double x = 0.0; x <= 12.0; x += 1.0)
                for (double yaw : {-0.8, 0.0, 0.8})
                    views.push_back({world.start + Vec3(x, 0, 0), yaw});
            Scene s{explore(world, views), {}};
            const Vec3 a = world.start + Vec3(0, -2, -0.5), b = world.start + Vec3(14, 2, 0.8);
            s.nodes = freeNodes(*s.map, hire::Box3(a.cwiseMin(b), a.cwiseMax(b)));
            return s;
        }();
        return scene;
    }

    const Scene &maze()
    {
        static const Scene scene = []
        {
            const hire::sim::World world = hire::sim::makeMazeWorld({}, 1);
            std::vector<std::pair<Vec3, double>> views;
            for (double dx : {0.0, 2.0, 4.0})
                for (double dy : {0.0, 2.0, 4.0})
                    for (int k = 0; k < 8; ++k)
                        views.push_back({world.start + Vec3(dx, dy, 0), k * M_PI / 4});
            Scene s{explore(world, views), {}};
            const Vec3 a = world.start + Vec3(-1, -1, -0.5), b = world.start + Vec3(5, 5, 0.8);
            s.nodes = freeNodes(*s.map, hire::Box3(a.cwiseMin(b), a.cwiseMax(b)));
            return s;
        }();
        return scene;
    }

    const Scene &openUnknown()
    {
        static const Scene scene = []
        {
            hire::MapParams p;
            p.bounds = hire::Box3(Vec3(0, 0, 0), Vec3(20, 20, 6));
            p.distanceField = false;
            Scene s{std::make_unique<hire::OccupancyMap>(p), {}};
            for (int k = 0; k < 32; ++k)
                s.nodes.push_back(Vec3(10.0 + 0.03 * k, 10.0 - 0.02 * k, 3.0 + 0.01 * k));
            return s;
        }();
        return scene;
    }

    void evaluate(benchmark::State &state, const Scene &scene, double beamWidth,
                  int surfaceGapDepth = 0)
    {
        InformationGainParams p;
        p.beamWidthVoxels = beamWidth;
        p.surfaceGapDepth = surfaceGapDepth;
        const InformationGain ig(p);
        ig.prepare(scene.map->resolution());
        std::size_t i = 0;
        double gain = 0.0;
        for (auto _ : state)
        {
            const auto g = ig.evaluate(*scene.map, scene.nodes[i++ % scene.nodes.size()]);
            gain += g[0];
            benchmark::DoNotOptimize(gain);
        }
        state.counters["table_entries"] = double(ig.tableSize(scene.map->resolution()));
    }

    /// Error of evaluate() against bruteForce() over 16 nodes x 8 bins, as counters (%):
    ///  - err_pct: sum over bins of |evaluate - exact| / sum of exact, exact at the true position;
    ///  - err_centre_pct: the same against the exact count from the node's voxel centre, where
    ///    evaluate() places the camera (the occlusion approximation alone);
    ///  - worst_of_best_pct: the largest |evaluate - exact| of a bin relative to the node's best
    ///    exact bin (what matters for ranking views).
    void accuracyCounters(benchmark::State &state, const Scene &scene, double beamWidth)
    {
        static std::map<std::pair<const Scene *, double>, std::array<double, 3>> cache;
        const auto key = std::make_pair(&scene, beamWidth);
        if (cache.find(key) == cache.end())
        {
            InformationGainParams p;
            p.beamWidthVoxels = beamWidth;
            const InformationGain ig(p);
            double err = 0.0, errCentre = 0.0, exactSum = 0.0, centreSum = 0.0, worst = 0.0;
            for (std::size_t n = 0; n < 16; ++n)
            {
                const Vec3 &q = scene.nodes[n];
                Eigen::Vector3i idx;
                scene.map->toIndex(q, idx);
                const Vec3 centre = scene.map->indexCenter(idx);
                const auto g = ig.evaluate(*scene.map, q);
                std::vector<double> exact, atCentre;
                for (int b = 0; b < 32; b += 4)
                {
                    exact.push_back(double(ig.bruteForce(*scene.map, q, b * M_PI / 16)));
                    atCentre.push_back(double(ig.bruteForce(*scene.map, centre, b * M_PI / 16)));
                }
                const double best = std::max(1.0, *std::max_element(exact.begin(), exact.end()));
                for (std::size_t k = 0; k < exact.size(); ++k)
                {
                    err += std::abs(g[4 * k] - exact[k]);
                    errCentre += std::abs(g[4 * k] - atCentre[k]);
                    exactSum += exact[k];
                    centreSum += atCentre[k];
                    worst = std::max(worst, std::abs(g[4 * k] - exact[k]) / best);
                }
            }
            cache[key] = {100.0 * err / std::max(1.0, exactSum),
                          100.0 * errCentre / std::max(1.0, centreSum), 100.0 * worst};
        }
        state.counters["err_pct"] = cache[key][0];
        state.counters["err_centre_pct"] = cache[key][1];
        state.counters["worst_of_best_pct"] = cache[key][2];
    }

    void BM_IG_Corridor(benchmark::State &s)
    {
        const double w = double(s.range(0)) / 10.0;  // the argument is 10 x beamWidthVoxels
        evaluate(s, corridor(), w);
        accuracyCounters(s, corridor(), w);
    }
    void BM_IG_Maze40(benchmark::State &s)
    {
        evaluate(s, maze(), 2.0);
        accuracyCounters(s, maze(), 2.0);
    }
    /// Rays stopped at surface gaps (the argument is surfaceGapDepth; 0 is eq. 2), side by side.
    void BM_IG_SurfaceGaps_Corridor(benchmark::State &s)
    {
        evaluate(s, corridor(), 2.0, int(s.range(0)));
    }
    void BM_IG_SurfaceGaps_Maze40(benchmark::State &s)
    {
        evaluate(s, maze(), 2.0, int(s.range(0)));
    }
    void BM_IG_OpenUnknown(benchmark::State &s)
    {
        evaluate(s, openUnknown(), 2.0);
    }

    void BM_IG_TableBuild(benchmark::State &s)
    {
        for (auto _ : s)
            benchmark::DoNotOptimize(InformationGain().tableSize(0.1));
    }

    void BM_IG_BruteForceOneYaw_Corridor(benchmark::State &s)
    {
        const InformationGain ig;
        std::size_t i = 0;
        for (auto _ : s)
            benchmark::DoNotOptimize(
                ig.bruteForce(*corridor().map, corridor().nodes[i++ % 32], 0.0));
    }
}  // namespace

BENCHMARK(BM_IG_Corridor)->Arg(10)->Arg(15)->Arg(20)->Arg(30)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_IG_Maze40)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_IG_SurfaceGaps_Corridor)->Arg(0)->Arg(2)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_IG_SurfaceGaps_Maze40)->Arg(0)->Arg(2)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_IG_OpenUnknown)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_IG_TableBuild)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_IG_BruteForceOneYaw_Corridor)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
