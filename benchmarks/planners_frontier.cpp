// Frontier detection (paper IV-A) on partly explored maps: a 40 x 5 x 2.5 m corridor (the
// speed target: detect() <= 1 ms median) and a 40 x 40 x 2.5 m maze, both at 0.1 m, explored by
// inserting the simulator's depth images along a short flight. BM_SliceImages_* builds the slice
// images only, so blob detection costs the difference.
#include <benchmark/benchmark.h>

#include "frontier_bench_maps.h"
#include "hire/planners/hire/FrontierDetector.h"

namespace
{
    using hire::planners::FrontierDetector;
    using hire::planners::FrontierDetectorParams;

    const hire::OccupancyMap &corridor()
    {
        static const auto map = hire::bench::exploredCorridor();
        return *map;
    }

    const hire::OccupancyMap &maze()
    {
        static const auto map = hire::bench::exploredMaze();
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
