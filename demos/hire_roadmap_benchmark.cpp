// hire_roadmap_benchmark: point-to-point queries on the map a finished exploration left, answered
// by HIRE's roadmap (a GoalState makes HIRE::solve a point-to-point query) and by OMPL's PRM,
// LazyPRM, RRTConnect and RRT* on the same OctoMap validity checker, through
// ompl::tools::Benchmark; writes the OMPL log and the ompl_benchmark_statistics database.
#include <ompl/base/ScopedState.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "ToolMain.h"
#include "hire/core/FileAccess.h"
#include "hire/episode/BenchmarkQueries.h"
#include "hire/episode/BenchmarkResults.h"
#include "hire/episode/BenchmarkSweep.h"
#include "hire/episode/Episode.h"
#include "hire/planners/PlannerFactory.h"
#include "hire/sim/WorldLoader.h"
#include "hire/spaces/PositionYawStateSpace.h"
#include "hire/validity/OctomapValidity.h"

namespace fs = std::filesystem;
namespace ob = ompl::base;
namespace og = ompl::geometric;
using namespace hire;

namespace
{
    /// Per planner: solved runs, median time, mean solution length (from the recorded data).
    void printSummary(const ompl::tools::Benchmark &b)
    {
        // Lengths are in the state space's metric: metres plus yaw weight x radians.
        std::printf("%-24s %8s %12s %14s\n", "planner", "solved", "median t (s)", "mean length");
        for (const auto &p : b.getRecordedExperimentData().planners)
        {
            std::vector<double> times;
            double length = 0.0;
            int solved = 0;
            for (const auto &run : p.runs)
            {
                times.push_back(std::stod(run.at("time REAL")));
                if (run.at("solved BOOLEAN") == "1")
                {
                    ++solved;
                    length += std::stod(run.at("solution length REAL"));
                }
            }
            std::sort(times.begin(), times.end());
            const double median = times.empty() ? 0.0 : times[times.size() / 2];
            std::printf("%-24s %4d/%-3zu %12.4f %14.2f\n", p.name.c_str(), solved, p.runs.size(),
                        median, solved > 0 ? length / solved : 0.0);
        }
    }
}  // namespace

int main(int argc, char **argv)
{
    CLI::App app{
        "Roadmap benchmark: seeded point-to-point queries in the known free space of an explored "
        "map, HIRE's roadmap vs PRM, LazyPRM, RRTConnect, RRT* (ompl::tools::Benchmark). Writes "
        "DIR/roadmap_<world>.log and DIR/roadmap.db."};
    std::string world = "corridor", mapFile, outDir,
                planners = "hire,prm,lazyprm,rrtconnect,rrtstar";
    int worldSeed = 1;
    double exploreTime = 300.0, timeLimit = 1.0, memoryMb = 4096.0;
    episode::QueryParams qp;
    app.add_option("--world", world, "world the map belongs to (bounds, start)")
        ->capture_default_str();
    app.add_option("--world-seed", worldSeed, "seed of a procedural world")
        ->check(CLI::Range(std::int64_t(0), std::int64_t(2147483647)))
        ->capture_default_str();
    app.add_option("--map", mapFile,
                   "map.bt of a finished hire_explore run (default: explore first)");
    app.add_option("--explore-time", exploreTime,
                   "without --map: simulated seconds of the HIRE exploration that builds the map")
        ->capture_default_str();
    std::string names;
    for (const std::string &n : planners::queryPlannerNames())
        names += (names.empty() ? "" : ", ") + n;
    app.add_option("--planners", planners, "comma-separated: " + names)->capture_default_str();
    app.add_option("--queries", qp.count, "queries = runs per planner")->capture_default_str();
    app.add_option("--min-distance", qp.minDistance, "minimum start-goal distance (m)")
        ->capture_default_str();
    // Checked on the text, before the conversion to the unsigned seed (which wraps -1) and
    // before the exploration that builds the map.
    app.add_option("--seed", qp.seed, "seed of the queries and of OMPL's RNG")
        ->check(CLI::Range(std::int64_t(0), std::int64_t(2147483647)))
        ->capture_default_str();
    app.add_option("--time", timeLimit, "planning time limit per query (s)")->capture_default_str();
    app.add_option("--memory", memoryMb, "memory limit per query (MB)")->capture_default_str();
    app.add_option("--out", outDir, "output directory")->required();
    return tools::runTool(
        "hire_roadmap_benchmark", app, argc, argv,
        [&]
        {
            // Before any OMPL RNG exists, so that the planners' random streams follow the seed.
            ompl::RNG::setSeed(std::uint_fast32_t(qp.seed));
            ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
            qp.validate();
            requireInRange(timeLimit, 1e-3, 3600, "time per query (s)");
            requireInRange(memoryMb, 1, 1e7, "memory per query (MB)");
            std::vector<std::string> chosen;
            std::stringstream list(planners);
            for (std::string n; std::getline(list, n, ',');)
            {
                planners::requirePlannerName(n, planners::queryPlannerNames(), "--planners");
                chosen.push_back(n);
            }
            requireWritableFolder(outDir, "--out");
            if (!mapFile.empty())
                requireReadableFile(mapFile, "--map");
            fs::create_directories(outDir);
            sim::WorldOptions wopt;
            wopt.seed = std::uint64_t(worldSeed);
            const sim::World w = sim::loadWorld(world, wopt);
            if (mapFile.empty())
            {
                episode::EpisodeConfig cfg;
                cfg.world = world;
                cfg.seed = worldSeed;
                cfg.timeLimit = exploreTime;
                cfg.outDir = (fs::path(outDir) / "exploration").string();
                cfg.pictures = false;
                std::cout << "exploring " << world << " for " << exploreTime << " simulated s ..."
                          << std::endl;
                const auto r = episode::runEpisode(cfg);
                std::cout << "coverage " << r.summary["coverage"] << ", map " << cfg.outDir
                          << "/map.bt" << std::endl;
                mapFile = cfg.outDir + "/map.bt";
            }
            MapParams mp;
            mp.bounds = w.bounds;
            std::shared_ptr<const OccupancyMap> map = OccupancyMap::load(mapFile, mp);

            auto space = std::make_shared<spaces::PositionYawStateSpace>(w.bounds);
            auto si = std::make_shared<ob::SpaceInformation>(space);
            validity::installOctomapValidity(si, map);
            si->setup();
            const auto reachable = episode::reachableFreePositions(si, w.start, qp);
            const auto queries = episode::makePointQueries(reachable, qp);
            std::cout << reachable.size() << " reachable lattice positions, " << queries.size()
                      << " queries" << std::endl;

            og::SimpleSetup ss(si);
            ob::ScopedState<> start(space), goal(space);
            auto setQuery = [&](const episode::PointQuery &q)
            {
                spaces::PositionYawStateSpace::set(start.get(), q.start, q.startYaw);
                spaces::PositionYawStateSpace::set(goal.get(), q.goal, q.goalYaw);
                ss.setStartAndGoalStates(start, goal);
            };
            setQuery(queries.front());
            ompl::tools::Benchmark b(ss, "hire-roadmap-" + episode::worldTag(world));
            for (const std::string &n : chosen)
                b.addPlanner(planners::makeQueryPlanner(n, si, map, int(qp.seed)));
            b.addExperimentParameter("world", "VARCHAR(1024)", world);
            b.addExperimentParameter("map", "VARCHAR(1024)", mapFile);
            b.addExperimentParameter("query_seed", "INTEGER", std::to_string(qp.seed));
            b.addExperimentParameter("min_distance", "REAL", std::to_string(qp.minDistance));
            // Every planner answers the same queries in the same order: run k = query k.
            std::size_t next = 0;
            b.setPlannerSwitchEvent([&](const ob::PlannerPtr &) { next = 0; });
            b.setPreRunEvent([&](const ob::PlannerPtr &)
                             { setQuery(queries[next % queries.size()]); });
            b.setPostRunEvent(
                [&](const ob::PlannerPtr &, ompl::tools::Benchmark::RunProperties &run)
                {
                    const auto &q = queries[next % queries.size()];
                    run["query INTEGER"] = std::to_string(next);
                    run["query_distance REAL"] = std::to_string((q.goal - q.start).norm());
                    ++next;
                });
            ompl::tools::Benchmark::Request req(timeLimit, memoryMb, unsigned(queries.size()));
            req.displayProgress = true;
            req.saveConsoleOutput = false;
            b.benchmark(req);
            const std::string log =
                (fs::path(outDir) / ("roadmap_" + episode::worldTag(world) + ".log")).string();
            if (!b.saveResultsToFile(log.c_str()))
                throw InvalidInput("cannot write the benchmark log " + log);
            printSummary(b);

            episode::ResultsParams rp;
            const std::string db = (fs::path(outDir) / "roadmap.db").string();
            if (!fs::exists(rp.statisticsScript))
                std::cout << "skipped " << db << ": " << rp.statisticsScript << " is missing\n";
            else
            {
                const auto r = episode::runOmplStatistics({log}, db, rp);
                std::cout << (r.ok() ? "database " + db
                                     : "ompl_benchmark_statistics failed: " + r.describe() + " (" +
                                           db + ".txt)")
                          << "\n";
            }
            std::cout << "log " << log << std::endl;
            return 0;
        });
}
