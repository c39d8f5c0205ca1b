// Frontier detection (paper IV-A) on partly explored maps: a 40 x 5 x 2.5 m corridor (the
// speed target: detect() <= 1 ms median) and a 40 x 40 x 2.5 m maze, both at 0.1 m, explored by
// inserting the simulator's depth images along a short flight. BM_SliceImages_* builds the slice
// images only, so blob detection costs the difference.
#include <benchmark/benchmark.h>

#include <memory>

#include "hire/map/OccupancyMap.h"
#include "hire/planners/hire/FrontierDetector.h"
#include "hire/sim/DepthCamera.h"
#include "hire/sim/ProceduralWorlds.h"

namespace
{
    using hire::Vec3;
    using hire::planners::FrontierDetector;
    using hire::planners::FrontierDetectorParams;

    /// A map of world explored by depth images from the given (position, yaw) views.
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
            const hire::DepthImage image = camera.render(world, 0.0, body);
            map->insertDepthImage(image, camera.intrinsics(), body * hire::opticalToBody(), 0.05,
                                  camera.params().range);
        }
        return map;
    }

    /// Corridor explored for its first 12 m (views every metre, looking ahead and to the sides).
    const hire::OccupancyMap &corridor()
    {
        static const auto map = []
        {
            const hire::sim::World world = hire::sim::makeCorridorWorld({}, 1);
            std::vector<std::pair<Vec3, double>> views;
            for (double x = 0.0; x <= 12.0; x += 1.0)
                for (double yaw : {-0.8, 0.0, 0.8})
                    views.push_back({world.start + Vec3(x, 0, 0), yaw});
            return explore(world, views);
        }();
        return *map;
    }

    /// 40 x 40 m maze explored around its start (a full turn at nine points 2 m apart).
    const hire::OccupancyMap &maze()
    {
        static const auto map = []
        {
            const hire::sim::World world = hire::sim::makeMazeWorld({}, 1);
            std::vector<std::pair<Vec3, double>> views;
            for (double dx : {0.0, 2.0, 4.0})
                for (double dy : {0.0, 2.0, 4.0})
                    for (int k = 0; k < 8; ++k)
                        views.push_back({world.start + Vec3(dx, dy, 0), k * M_PI / 4});
            return explore(world, views);
        }();
        return *map;
    }

    void detect(benchmark::State &state, const hire::OccupancyMap &map)
    {
        FrontierDetectorParams p;
        p.downsample = int(state.range(0));
        const FrontierDetector detector(p);
        std::size_t regions = 0;
        for (auto _ : state)
        {
            const auto r = detector.detect(map);
            regions = r.size();
            benchmark::DoNotOptimize(r.data());
        }
        state.counters["regions"] = double(regions);
        state.counters["slices"] = double(detector.sliceHeights(map).size());
        state.counters["pixels_per_slice"] =
            double(detector.geometry(map).rows) * detector.geometry(map).cols;
    }

    void sliceImages(benchmark::State &state, const hire::OccupancyMap &map)
    {
        FrontierDetectorParams p;
        p.downsample = int(state.range(0));
        const FrontierDetector detector(p);
        const std::vector<double> heights = detector.sliceHeights(map);
        for (auto _ : state)
            for (double z : heights)
            {
                const cv::Mat image = detector.sliceImage(map, z);
                benchmark::DoNotOptimize(image.data);
            }
    }

    void BM_Detect_Corridor(benchmark::State &s)
    {
        detect(s, corridor());
    }
    void BM_SliceImages_Corridor(benchmark::State &s)
    {
        sliceImages(s, corridor());
    }
    void BM_Detect_Maze40(benchmark::State &s)
    {
        detect(s, maze());
    }
    void BM_SliceImages_Maze40(benchmark::State &s)
    {
        sliceImages(s, maze());
    }
}  // namespace

BENCHMARK(BM_Detect_Corridor)->Arg(1)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SliceImages_Corridor)->Arg(1)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Detect_Maze40)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SliceImages_Maze40)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
