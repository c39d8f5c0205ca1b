// One planning iteration of each exploration baseline (NBVP, frontier, tour) on the built-in
// corridor (40 x 5 x 2.5 m) explored by the simulator's depth camera over its first 12 m, the
// robot at 10 m. Every iteration starts cold (planner clear()), so the tour's caches and NBVP's
// kept branch do not help; the counters are the Table III component medians' raw material (ms
// of the last iteration) and the length of the returned path.
#include <benchmark/benchmark.h>

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>
#include <memory>

#include "hire/planners/ExplorationPlanner.h"
#include "hire/planners/PlannerFactory.h"
#include "hire/planners/hire/InformativeViewGoal.h"
#include "hire/sim/DepthCamera.h"
#include "hire/sim/ProceduralWorlds.h"
#include "hire/spaces/PositionYawStateSpace.h"
#include "hire/validity/OctomapValidity.h"

namespace
{
    using hire::Vec3;
    using hire::spaces::PositionYawStateSpace;
    namespace ob = ompl::base;

    struct Scene
    {
        std::shared_ptr<hire::OccupancyMap> map;
        ob::SpaceInformationPtr si;
        Vec3 robot;
    };

    const Scene &corridor()
    {
        static const Scene scene = []
        {
            ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
            const hire::sim::World world = hire::sim::makeCorridorWorld({}, 1);
            hire::MapParams p;
            p.bounds = world.bounds;
            auto map = std::make_shared<hire::OccupancyMap>(p);
            hire::sim::DepthCamera camera;
            for (double x = 0.0; x <= 12.0; x += 1.0)
                for (double yaw : {-0.8, 0.0, 0.8})
                {
                    const Eigen::Isometry3d body =
                        Eigen::Translation3d(world.start + Vec3(x, 0, 0)) *
                        Eigen::AngleAxisd(yaw, Vec3::UnitZ());
                    map->insertDepthImage(camera.render(world, 0.0, body), camera.intrinsics(),
                                          body * hire::opticalToBody(), 0.05,
                                          camera.params().range);
                }
            auto space = std::make_shared<PositionYawStateSpace>(world.bounds);
            auto si = std::make_shared<ob::SpaceInformation>(space);
            hire::validity::installOctomapValidity(si, map);
            si->setup();
            return Scene{map, si, world.start + Vec3(10, 0, 0)};
        }();
        return scene;
    }

    void iteration(benchmark::State &state, const std::string &name)
    {
        const Scene &s = corridor();
        ob::PlannerPtr planner = hire::planners::makeExplorationPlanner(name, s.si, s.map, 1);
        auto *exploration = dynamic_cast<hire::planners::ExplorationPlanner *>(planner.get());
        auto pdef = std::make_shared<ob::ProblemDefinition>(s.si);
        ob::ScopedState<PositionYawStateSpace> start(s.si);
        PositionYawStateSpace::set(start.get(), s.robot, 0.0);
        pdef->addStartState(start);
        pdef->setGoal(std::make_shared<hire::planners::InformativeViewGoal>(
            s.si,
            [exploration](const ob::State *st)
            { return exploration->viewGain(PositionYawStateSpace::position(st)); },
            exploration->minInformationGain()));
        planner->setProblemDefinition(pdef);
        planner->setup();
        hire::planners::ComponentTimes t;
        double length = 0.0;
        int solved = 0;
        for (auto _ : state)
        {
            planner->clear();
            pdef->clearSolutionPaths();
            solved += planner->solve(5.0) == ob::PlannerStatus::EXACT_SOLUTION;
            t = exploration->componentTimes();
        }
        if (auto path =
                std::dynamic_pointer_cast<ompl::geometric::PathGeometric>(pdef->getSolutionPath()))
            length = path->length();
        state.counters["solved_fraction"] = double(solved) / double(state.iterations());
        state.counters["frontier_ms"] = t.frontierMs;
        state.counters["roadmap_ms"] = t.roadmapMs;
        state.counters["prune_ig_ms"] = t.pruneGainMs;
        state.counters["path_ms"] = t.pathMs;
        state.counters["path_length_m"] = length;
    }

    void BM_Baseline_NBVP(benchmark::State &state)
    {
        iteration(state, "nbvp");
    }
    void BM_Baseline_Frontier(benchmark::State &state)
    {
        iteration(state, "frontier");
    }
    void BM_Baseline_Tour(benchmark::State &state)
    {
        iteration(state, "tour");
    }
}  // namespace

BENCHMARK(BM_Baseline_NBVP)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Baseline_Frontier)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Baseline_Tour)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
