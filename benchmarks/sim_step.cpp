// The simulation loop's cost: one physics step (UAV model + people + collision accounting) with
// the 9 walking people of the shared dynamic corridor (DESIGN.md §5), and one simulated second
// (100 steps, 10 depth frames, 10 people detections) to read off the real-time factor.

#include <benchmark/benchmark.h>

#include <fstream>

#include "hire/sim/ProceduralWorlds.h"
#include "hire/sim/Simulator.h"
#include "hire/sim/WorldLoader.h"

using namespace hire;
using namespace hire::sim;

namespace
{
    /// The shared 9-person corridor, or (when the shared worlds are absent) the procedural
    /// corridor with 9 people walking across it at 0.5 m/s (DESIGN.md §4).
    World dynamicCorridor()
    {
        const std::string path = std::string(HIRE_SHARED_WORLDS) + "/sdf/corridor_dynamic_9.world";
        if (std::ifstream(path).good())
            return loadWorld(path);
        World w = makeBuiltinWorld("corridor");
        for (int i = 0; i < 9; ++i)
        {
            Person p;
            p.name = "person" + std::to_string(i);
            p.waypoints = {Vec3(4.0 + 4.0 * i, -2.0, 0), Vec3(4.0 + 4.0 * i, 2.0, 0)};
            w.people.push_back(p);
        }
        return w;
    }

    /// A reference gliding down the corridor at 0.5 m/s (the UAV's path through the people).
    ReferenceState glide(const World &w, double t)
    {
        ReferenceState r;
        r.time = t;
        r.position = w.start + Vec3(0.5 * t, 0, 0);
        r.velocity = Vec3(0.5, 0, 0);
        return r;
    }
}  // namespace

static void BM_SimStep9People(benchmark::State &state)
{
    Simulator sim(dynamicCorridor());
    for (auto _ : state)
    {
        if (sim.time() > 60.0)
        {
            state.PauseTiming();
            sim = Simulator(dynamicCorridor());
            state.ResumeTiming();
        }
        sim.step(glide(sim.world(), sim.time()));
        benchmark::DoNotOptimize(sim.monitor().minClearanceDynamic());
    }
    state.counters["people"] = double(sim.world().people.size());
}
BENCHMARK(BM_SimStep9People)->Unit(benchmark::kMicrosecond);

static void BM_SimSecond9People(benchmark::State &state)
{
    Simulator sim(dynamicCorridor());
    std::size_t detections = 0;
    for (auto _ : state)
    {
        if (sim.time() > 60.0)
        {
            state.PauseTiming();
            sim = Simulator(dynamicCorridor());
            state.ResumeTiming();
        }
        for (int i = 0; i < 100; ++i)
        {
            sim.step(glide(sim.world(), sim.time()));
            if (sim.cameraDue())
            {
                const DepthImage img = sim.renderDepth();
                benchmark::DoNotOptimize(img.depth.data());
                detections += sim.detectPeople().size();
            }
        }
    }
    state.counters["detections_per_s"] = double(detections) / double(state.iterations());
    state.counters["collisions_dynamic"] = double(sim.monitor().dynamicCollisions());
}
BENCHMARK(BM_SimSecond9People)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
