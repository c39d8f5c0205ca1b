// One simulated depth frame (96 x 64, 86 x 57 deg, 5 m: paper Table I) in the worlds the
// benchmarks fly: the corridor (about 13 boxes), a 40 x 40 m maze, a hand-built 40 x 40 m grid
// maze with hundreds of separate boxes, and the shared OctoMap world. Target: <= 1 ms median.

#include <benchmark/benchmark.h>

#include <fstream>
#include <random>

#include "hire/map/DepthImage.h"
#include "hire/sim/DepthCamera.h"
#include "hire/sim/ProceduralWorlds.h"
#include "hire/sim/StaticScene.h"
#include "hire/sim/WorldLoader.h"

using namespace hire;
using namespace hire::sim;

namespace
{
    /// 20 x 20 cells of 2 m: each cell edge carries a separate 0.2 m wall with probability 1/2,
    /// and a pillar stands in every fourth cell.
    World gridMaze(std::uint64_t seed)
    {
        std::mt19937_64 rng(seed);
        std::bernoulli_distribution wall(0.5), pillar(0.25);
        World w;
        w.name = "grid-maze";
        w.bounds = Box3(Vec3(0, 0, 0), Vec3(40, 40, 2.5));
        const double cell = 2.0, thick = 0.2, height = 2.5;
        auto add = [&](const Vec3 &c, const Vec3 &s)
        {
            OrientedBox b;
            b.name = "b" + std::to_string(w.boxes.size());
            b.center = c;
            b.size = s;
            w.boxes.push_back(b);
        };
        for (int i = 0; i <= 20; ++i)
            for (int j = 0; j < 20; ++j)
            {
                const bool border = i == 0 || i == 20;
                if (border || wall(rng))
                    add(Vec3(i * cell, (j + 0.5) * cell, height / 2), Vec3(thick, cell, height));
                if (border || wall(rng))
                    add(Vec3((j + 0.5) * cell, i * cell, height / 2), Vec3(cell, thick, height));
            }
        for (int i = 0; i < 20; ++i)
            for (int j = 0; j < 20; ++j)
                if (pillar(rng))
                    add(Vec3((i + 0.5) * cell + 0.5, (j + 0.5) * cell + 0.5, 1.0),
                        Vec3(0.3, 0.3, 2.0));
        return w;
    }

    /// Free camera poses spread over the world's bounds (seeded), z = 1 m.
    std::vector<Eigen::Isometry3d> freePoses(const World &w, int n)
    {
        std::mt19937_64 rng(5);
        std::uniform_real_distribution<double> x(w.bounds.min().x(), w.bounds.max().x());
        std::uniform_real_distribution<double> y(w.bounds.min().y(), w.bounds.max().y());
        std::uniform_real_distribution<double> yaw(-M_PI, M_PI);
        std::vector<Eigen::Isometry3d> poses;
        while (int(poses.size()) < n)
        {
            const Vec3 p(x(rng), y(rng), 1.0);
            if (!w.collidesStatic(p, Vec3(0.25, 0.25, 0.15), 0.0))
                poses.push_back(bodyPose(p, yaw(rng)));
        }
        return poses;
    }

    void renderLoop(benchmark::State &state, World world)
    {
        world.prepare();
        DepthCamera cam;
        const auto poses = freePoses(world, 64);
        std::size_t k = 0, returns = 0, frames = 0;
        for (auto _ : state)
        {
            const DepthImage img = cam.render(world, 0.0, poses[k++ % poses.size()]);
            benchmark::DoNotOptimize(img.depth.data());
            for (float d : img.depth)
                returns += d > 0.0f;
            ++frames;
        }
        state.counters["boxes"] = double(world.boxes.size());
        state.counters["returns_per_frame"] = double(returns) / double(frames);
    }

    bool exists(const std::string &path)
    {
        return std::ifstream(path).good();
    }
}  // namespace

static void BM_CameraCorridorProcedural(benchmark::State &state)
{
    renderLoop(state, makeBuiltinWorld("corridor"));
}
BENCHMARK(BM_CameraCorridorProcedural)->Unit(benchmark::kMicrosecond);

static void BM_CameraCorridorSdf(benchmark::State &state)
{
    const std::string path = std::string(HIRE_SHARED_WORLDS) + "/sdf/corridor_dynamic_9.world";
    if (!exists(path))
    {
        state.SkipWithError("shared corridor world not found");
        return;
    }
    renderLoop(state, loadWorld(path));
}
BENCHMARK(BM_CameraCorridorSdf)->Unit(benchmark::kMicrosecond);

static void BM_CameraMaze40Procedural(benchmark::State &state)
{
    renderLoop(state, makeBuiltinWorld("maze"));
}
BENCHMARK(BM_CameraMaze40Procedural)->Unit(benchmark::kMicrosecond);

static void BM_CameraMaze40Grid(benchmark::State &state)
{
    renderLoop(state, gridMaze(3));
}
BENCHMARK(BM_CameraMaze40Grid)->Unit(benchmark::kMicrosecond);

static void BM_CameraOctomapBox(benchmark::State &state)
{
    const std::string path = std::string(HIRE_SHARED_WORLDS) + "/octomap/box.bt";
    if (!exists(path))
    {
        state.SkipWithError("shared OctoMap world not found");
        return;
    }
    renderLoop(state, loadWorld(path));
}
BENCHMARK(BM_CameraOctomapBox)->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
