// Depth-image insertion into OccupancyMap (ray casting + octree update + mirror + distance
// field), at the paper's camera (86 x 57 deg, 5 m, 0.1 m voxels), in a room with walls 2-6 m
// away, window (no-return) pixels and drop-outs; the camera moves one step per iteration along
// a circle of kFrames viewpoints. The distance field is updated when it is next read; each frame
// is read once after its insertion (the cost of a field kept up to date at every frame) unless a
// benchmark says otherwise: ReadEvery8 reads it once per 8 frames (a lap is 6 such blocks, so no
// pending change is dropped with the map), closer to the exploration loop, which reads it when
// it plans (every 0.5-6 s at 10 frames/s).
//   Explore: every frame is the first visit of its viewpoint (the map is rebuilt, untimed, after
//            each lap): new walls keep appearing, as while exploring.
//   Revisit: a lap was flown before timing: mostly re-hits, as while hovering or re-planning.
//   Cold:    every frame goes into an empty map (all voxels new).
#include <benchmark/benchmark.h>

#include "map_bench_scene.h"

namespace
{
    using namespace hire;

    constexpr int kFrames = 48;  ///< viewpoints per lap

    CameraIntrinsics camera(int width, int height)
    {
        return CameraIntrinsics::fromFov(width, height, bench::kHfov, bench::kVfov);
    }

    /// Inserts frame f; with read, reads the distance field (bringing it up to date).
    void insert(OccupancyMap &map, const CameraIntrinsics &k, const bench::Frame &f,
                bool read = true)
    {
        map.insertDepthImage(f.image, k, f.pose, bench::kMinRange, bench::kMaxRange);
        if (read)
            benchmark::DoNotOptimize(map.distance(f.pose.translation()));
    }

    void explore(benchmark::State &state, int width, int height, bool distanceField,
                 std::size_t readEvery = 1)
    {
        const CameraIntrinsics k = camera(width, height);
        const auto frames = bench::RoomScene().frames(k, kFrames, 1);
        MapParams p;
        p.distanceField = distanceField;
        auto map = std::make_unique<OccupancyMap>(p);
        std::size_t i = 0, changes = 0;
        for (auto _ : state)
        {
            if (i == frames.size())
            {
                state.PauseTiming();
                map = std::make_unique<OccupancyMap>(p);
                i = 0;
                state.ResumeTiming();
            }
            insert(*map, k, frames[i], (i + 1) % readEvery == 0);
            ++i;
            state.PauseTiming();
            changes += map->takeChanges().size();
            state.ResumeTiming();
        }
        state.counters["changes_per_frame"] = double(changes) / double(state.iterations());
    }

    void revisit(benchmark::State &state, int width, int height, bool distanceField,
                 double maxDistance = MapParams().maxDistance)
    {
        const CameraIntrinsics k = camera(width, height);
        const auto frames = bench::RoomScene().frames(k, kFrames, 1);
        MapParams p;
        p.distanceField = distanceField;
        p.maxDistance = maxDistance;
        OccupancyMap map(p);
        for (const auto &f : frames)
            insert(map, k, f);
        map.takeChanges();
        std::size_t i = 0, changes = 0;
        for (auto _ : state)
        {
            insert(map, k, frames[i++ % frames.size()]);
            state.PauseTiming();
            changes += map.takeChanges().size();
            state.ResumeTiming();
        }
        state.counters["changes_per_frame"] = double(changes) / double(state.iterations());
        state.counters["known_voxels"] = double(map.knownVoxelCount());
    }

    void cold(benchmark::State &state, int width, int height)
    {
        const CameraIntrinsics k = camera(width, height);
        const auto frames = bench::RoomScene().frames(k, 8, 2);
        std::size_t i = 0;
        for (auto _ : state)
        {
            state.PauseTiming();
            auto map = std::make_unique<OccupancyMap>();
            state.ResumeTiming();
            insert(*map, k, frames[i++ % frames.size()]);
            state.PauseTiming();
            map.reset();
            state.ResumeTiming();
        }
    }

    void BM_Insert96x64Explore(benchmark::State &s)
    {
        explore(s, 96, 64, true);
    }
    void BM_Insert96x64ExploreReadEvery8(benchmark::State &s)
    {
        explore(s, 96, 64, true, 8);
    }
    void BM_Insert96x64ExploreNoDistanceField(benchmark::State &s)
    {
        explore(s, 96, 64, false);
    }
    void BM_Insert96x64Revisit(benchmark::State &s)
    {
        revisit(s, 96, 64, true);
    }
    void BM_Insert96x64RevisitNoDistanceField(benchmark::State &s)
    {
        revisit(s, 96, 64, false);
    }
    /// The distance field's cost grows with its range: the same with 1 m instead of 2 m.
    void BM_Insert96x64RevisitMaxDistance1m(benchmark::State &s)
    {
        revisit(s, 96, 64, true, 1.0);
    }
    void BM_Insert96x64Cold(benchmark::State &s)
    {
        cold(s, 96, 64);
    }
    void BM_Insert640x480Explore(benchmark::State &s)
    {
        explore(s, 640, 480, true);
    }
    void BM_Insert640x480Revisit(benchmark::State &s)
    {
        revisit(s, 640, 480, true);
    }
    void BM_Insert640x480Cold(benchmark::State &s)
    {
        cold(s, 640, 480);
    }
}  // namespace

BENCHMARK(BM_Insert96x64Explore)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_Insert96x64ExploreReadEvery8)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_Insert96x64ExploreNoDistanceField)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_Insert96x64Revisit)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Insert96x64RevisitNoDistanceField)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Insert96x64RevisitMaxDistance1m)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Insert96x64Cold)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Insert640x480Explore)->Unit(benchmark::kMillisecond)->MinTime(5.0);
BENCHMARK(BM_Insert640x480Revisit)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Insert640x480Cold)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
