// Ground-truth cost on the large world (task: coverage must be cheap enough to call once per
// simulated second on a 40 x 40 x 2.5 m world, ~4M voxels at the 0.1 m map resolution).

#include <benchmark/benchmark.h>

#include <filesystem>

#include "hire/map/OccupancyMap.h"
#include "hire/sim/GroundTruth.h"
#include "hire/sim/WorldLoader.h"

namespace
{
    const hire::sim::World &maze()
    {
        static const hire::sim::World w = hire::sim::loadWorld("maze");
        return w;
    }

    /// Flood fill of the 40 x 40 x 2.5 m maze (4M voxels).
    void BM_GroundTruthBuildMaze(benchmark::State &state)
    {
        for (auto _ : state)
        {
            hire::sim::GroundTruth gt(maze());
            benchmark::DoNotOptimize(gt.reachableCount());
        }
    }
    BENCHMARK(BM_GroundTruthBuildMaze)->Unit(benchmark::kMillisecond);

    /// One coverage() call against an aligned 0.1 m map with half the maze known.
    void BM_CoverageMaze(benchmark::State &state)
    {
        const hire::sim::GroundTruth gt(maze());
        hire::MapParams p;
        p.bounds = maze().bounds;
        p.distanceField = false;
        hire::OccupancyMap map(p);
        map.setBox(hire::Box3(hire::Vec3(0.01, 0.01, 0.01), hire::Vec3(20.01, 39.99, 2.49)),
                   hire::VoxelState::Free);
        for (auto _ : state)
            benchmark::DoNotOptimize(gt.coverage(map));
        state.counters["reachable_voxels"] = double(gt.reachableCount());
    }
    BENCHMARK(BM_CoverageMaze)->Unit(benchmark::kMillisecond);

    /// Loading the authors' corridor world through SDFormat, with the start check.
    void BM_LoadCorridorSdf(benchmark::State &state)
    {
        const std::string path =
            (std::filesystem::path(HIRE_SHARED_WORLDS) / "sdf/corridor_dynamic_9.world").string();
        if (!std::filesystem::exists(path))
        {
            state.SkipWithError("shared worlds not found (HIRE_SHARED_WORLDS)");
            return;
        }
        for (auto _ : state)
            benchmark::DoNotOptimize(hire::sim::loadWorld(path).boxes.size());
    }
    BENCHMARK(BM_LoadCorridorSdf)->Unit(benchmark::kMillisecond);
}  // namespace

BENCHMARK_MAIN();
