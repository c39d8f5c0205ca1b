#include "hire/episode/Episode.h"

#include <ompl/base/PlannerData.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <sys/resource.h>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "EpisodeSummary.h"
#include "MissionLog.h"
#include "ReplayRecorder.h"
#include "hire/core/FileAccess.h"
#include "hire/core/GridSize.h"
#include "hire/episode/BuildInfo.h"
#include "hire/episode/ConfigFile.h"
#include "hire/episode/Pictures.h"
#include "hire/planners/PlannerFactory.h"
#include "hire/sim/GroundTruth.h"
#include "hire/spaces/PositionYawStateSpace.h"
#include "hire/validity/OctomapValidity.h"

namespace hire::episode
{
    void EpisodeConfig::validate() const
    {
        table().check(*this);
        requireInRange(controlPeriod, simulator.dt, 1.0, "control period (s)");
        MapParams::table().check(map);
        map.sensor.validate();
        robot.validate();
        requireInRange(floorClearance, 0.0, 5.0, "robot floor clearance (m)");
        explorer.validate();
        simulator.validate();
        worldOptions.validate();
    }

    Box3 planningBounds(const sim::World &world, const EpisodeConfig &cfg)
    {
        Box3 b = world.bounds;
        const double low = b.min().z() + cfg.robot.halfExtents().z() + cfg.floorClearance;
        // The planner's box stays below the top of the bounds (the map knows nothing above it):
        // no valid state lies higher, and a trajectory bounded by these (the optimiser's
        // boundedDistanceFunction) stays where the map can tell whether it is free.
        const double high = b.max().z() - cfg.robot.checkedHalfExtents().z();
        if (world.floor && low < b.max().z())
            b.min().z() = std::max(b.min().z(), low);
        if (high > b.min().z())
            b.max().z() = high;
        return b;
    }

    double sensorRange(const EpisodeConfig &cfg)
    {
        return std::min(cfg.simulator.camera.range, cfg.explorer.depthMaxRange);
    }

    exploration::ExplorerParams explorerParams(const EpisodeConfig &cfg)
    {
        exploration::ExplorerParams p = cfg.explorer;
        p.depthMaxRange = sensorRange(cfg);
        return p;
    }

    ompl::base::PlannerPtr makePlanner(const EpisodeConfig &cfg,
                                       const ompl::base::SpaceInformationPtr &si,
                                       const std::shared_ptr<const OccupancyMap> &map)
    {
        ompl::base::PlannerPtr planner =
            planners::makeExplorationPlanner(cfg.planner, si, map, cfg.seed);
        for (const auto &[key, value] : cfg.plannerParams)
            if (!planner->params().setParam(key, value))
                throw InvalidInput("planner parameter " + key + " = " + value +
                                   " refused (unknown or out of range)");
        planners::CameraModel camera;
        camera.hfovDeg = cfg.simulator.camera.hfovDeg;
        camera.vfovDeg = cfg.simulator.camera.vfovDeg;
        camera.range = sensorRange(cfg);
        dynamic_cast<planners::ExplorationPlanner &>(*planner).setCameraModel(camera);
        return planner;
    }

    sim::RobotReachParams robotReach(const sim::World &world, const EpisodeConfig &cfg)
    {
        sim::RobotReachParams reach;
        reach.halfExtents = cfg.robot.checkedHalfExtents();
        reach.centreBounds = planningBounds(world, cfg);
        reach.range = sensorRange(cfg);
        reach.vfovDeg = cfg.simulator.camera.vfovDeg;
        return reach;
    }

    sim::ReferenceTourParams referenceTour(const EpisodeConfig &cfg)
    {
        sim::ReferenceTourParams p;
        p.range = sensorRange(cfg);
        p.hfovDeg = cfg.simulator.camera.hfovDeg;
        p.vfovDeg = cfg.simulator.camera.vfovDeg;
        return p;
    }

    namespace
    {
        /// The out folder, and every file an episode may write there, checked before the
        /// mission so that its result is not lost at the end to a file that cannot be written.
        void requireWritableOutputs(const std::string &dir)
        {
            requireWritableFolder(dir, "run.out (--out)");
            for (const char *name :
                 {"summary.json", "map.bt", "trajectory.csv", "people.csv", "iterations.csv",
                  "progress.csv", "map.png", "coverage.png", "exploration.avi", "config.yaml",
                  "build.json", "roadmap.graphml", "replay.json"})
                requireWritableFile(dir + "/" + name);
        }

        /// This process's peak resident set so far (MiB; getrusage), -1 when unknown.
        double peakRssMb()
        {
            rusage usage{};
            if (getrusage(RUSAGE_SELF, &usage) != 0)
                return -1.0;
            return double(usage.ru_maxrss) / 1024.0;  // Linux: KiB
        }

        std::string plannerLabel(const EpisodeConfig &cfg)
        {
            return cfg.plannerLabel.empty() ? cfg.planner : cfg.plannerLabel;
        }

        std::string formatPoint(const Vec3 &p)
        {
            char text[96];
            std::snprintf(text, sizeof text, "(%.2f, %.2f, %.2f)", p.x(), p.y(), p.z());
            return text;
        }

        /**
         * The planner refuses a start outside its state space on every iteration (HIRE:
         * INVALID_START), and the robot would hover there for the whole mission: such a start
         * is refused before any work. The bounds decide: the map around the start is cleared at
         * take-off (Explorer's M_init), and the world has moved the robot box out of geometry.
         */
        void requirePlannableStart(const sim::World &world, const EpisodeConfig &cfg,
                                   const ompl::base::StateSpacePtr &space)
        {
            ompl::base::ScopedState<> state(space);
            spaces::PositionYawStateSpace::set(state.get(), world.start, world.startYaw);
            if (space->satisfiesBounds(state.get()))
                return;
            const Box3 b = planningBounds(world, cfg);
            char why[256];
            if (world.start.z() < b.min().z())
                std::snprintf(why, sizeof why,
                              "below the lowest height the planner flies, z = %.2f m (the "
                              "floor + the robot's half height + robot.floor_clearance %.2f m)",
                              b.min().z(), cfg.floorClearance);
            else if (world.start.z() > b.max().z())
                std::snprintf(why, sizeof why,
                              "above the highest height the planner flies, z = %.2f m (the top "
                              "of the bounds - the planner box's half height)",
                              b.max().z());
            else
                std::snprintf(why, sizeof why, "outside the planning bounds %s - %s",
                              formatPoint(b.min()).c_str(), formatPoint(b.max()).c_str());
            const std::string what =
                cfg.start ? "run.start (--start) " + formatPoint(*cfg.start) : "the world's start";
            const std::string moved = world.startNote.empty() ? "" : " (" + world.startNote + ")";
            throw InvalidInput(what + moved + " is " + why +
                               ": the planner would refuse to plan from it for the whole mission");
        }
    }  // namespace

    namespace
    {
        /// The world of an episode, checked, and the planner's state space over it.
        struct EpisodeWorld
        {
            sim::World world;
            std::shared_ptr<spaces::PositionYawStateSpace> space;
        };

        EpisodeWorld loadEpisodeWorld(const EpisodeConfig &cfg)
        {
            sim::WorldOptions wopt = cfg.worldOptions;
            wopt.seed = std::uint64_t(cfg.seed);
            wopt.robotSize = cfg.robot.size;
            if (cfg.start)
                wopt.start = cfg.start;
            EpisodeWorld w{sim::loadWorld(cfg.world, wopt), nullptr};
            // The ground truth and the map are grids over the world's bounds: refused here when
            // too large, before either is allocated.
            requireGridWithin(w.world.bounds, cfg.map.resolution, cfg.map.maxGridVoxels,
                              "world '" + cfg.world + "'", "map.max_grid_voxels (--config)");
            w.space = std::make_shared<spaces::PositionYawStateSpace>(planningBounds(w.world, cfg));
            requirePlannableStart(w.world, cfg, w.space);
            return w;
        }

        sim::GroundTruthParams groundTruthParams(const sim::World &world, const EpisodeConfig &cfg)
        {
            sim::GroundTruthParams gtp;
            gtp.resolution = cfg.map.resolution;
            gtp.maxVoxels = cfg.map.maxGridVoxels;
            // Coverage is of the world as it is after its last scheduled change (a moved box's
            // old place is free space to explore, its new place is not).
            for (const sim::WorldEvent &e : world.events)
                gtp.time = std::max(gtp.time, e.time);
            return gtp;
        }

        Reference makeReference(const sim::GroundTruth &truth, const sim::World &world,
                                const EpisodeConfig &cfg)
        {
            Reference r;
            if (!cfg.referenceTour)
                return r;
            const auto t0 = std::chrono::steady_clock::now();
            r.tour.emplace(truth, world.start, referenceTour(cfg));
            r.seconds =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            return r;
        }

        /// The mission: the camera, the loop at the control period and the progress samples on
        /// the simulated clock, until the time limit or the explorer's completion; the replay's
        /// frames (when recording) at its period and at the end.
        void flyMission(const EpisodeConfig &cfg, const sim::World &world,
                        const sim::GroundTruth &truth, const OccupancyMap &map,
                        exploration::Explorer &explorer, sim::Simulator &simulator, MissionLog &log,
                        ReplayRecorder *replay)
        {
            ReferenceState ref;
            ref.position = simulator.uav().position();
            ref.yaw = simulator.uav().yaw();
            double nextControl = 0.0, nextProgress = 0.0, nextReplay = 0.0;
            auto sampleProgress = [&]()
            {
                log.progress({simulator.time(), truth.coverage(map),
                              map.exploredVolume(world.bounds), simulator.uav().flownLength(),
                              truth.viewableCoverage(map)});
            };
            while (simulator.time() < cfg.timeLimit && !explorer.complete())
            {
                const double t = simulator.time();
                if (simulator.cameraDue())
                {
                    const DepthImage depth = simulator.renderDepth();
                    explorer.setPeople(simulator.detectPeople(), t);
                    explorer.integrateDepth(depth, simulator.camera().intrinsics(),
                                            simulator.pose(), t);
                }
                if (t >= nextControl - 1e-9)
                {
                    nextControl += cfg.controlPeriod;
                    const auto &uav = simulator.uav();
                    ref = explorer.update(t, uav.position(), uav.velocity(), uav.yaw());
                    log.control(t, uav, world, explorer);
                }
                if (t >= nextProgress - 1e-9)
                {
                    nextProgress += cfg.progressPeriod;
                    sampleProgress();
                }
                if (replay != nullptr && t >= nextReplay - 1e-9)
                {
                    nextReplay += cfg.replayEvery;
                    replay->frame(t, simulator.uav(), world, explorer);
                }
                if (!cfg.outDir.empty())
                    log.draw(t, map, explorer, world, simulator.uav().position().z());
                simulator.step(ref);
            }
            sampleProgress();
            if (replay != nullptr)
                replay->frame(simulator.time(), simulator.uav(), world, explorer);
        }
    }  // namespace

    const std::vector<std::string> &machineFields()
    {
        static const std::vector<std::string> fields{
            "wall_time_s",      "real_time_factor", "planner_time_ms", "component_time_ms",
            "reference_time_s", "budget_hits",      "peak_rss_mb",     "mapping_time_ms"};
        return fields;
    }

    namespace
    {
        /// config.yaml and build.json: first, so that a mission that fails still says what ran it.
        void writeProvenance(const EpisodeConfig &cfg)
        {
            std::filesystem::create_directories(cfg.outDir);
            writeFileChecked(cfg.outDir + "/config.yaml",
                             [&](std::ostream &out) { out << configToYaml(cfg); });
            writeFileChecked(cfg.outDir + "/build.json", [&](std::ostream &out)
                             { out << buildInfo().toJson().dump(2) << "\n"; });
        }

        /// What a mission ran with and in, for the summary and the outputs.
        struct Mission
        {
            const EpisodeConfig &cfg;
            const sim::World &world;
            const sim::GroundTruth &truth;
            const OccupancyMap &map;
            const ompl::base::SpaceInformationPtr &si;
            const exploration::Explorer &explorer;
            const sim::Simulator &simulator;
            MissionLog &log;  ///< writes its files at the end (MissionLog::write)
        };

        /// The summary.json contract (README "World and output formats").
        nlohmann::json summarise(const Mission &m, const Reference &reference,
                                 std::chrono::steady_clock::time_point wall0)
        {
            nlohmann::json j;
            j["world"] = m.cfg.world;
            j["planner"] = plannerLabel(m.cfg);
            j["seed"] = m.cfg.seed;
            j["completed"] = m.explorer.complete();
            j["exploration_time_s"] = m.simulator.time();
            summariseCoverage(m.log.progressSamples().back(), m.truth, m.map, reference,
                              m.simulator.uav().flownLength(), j);
            summariseSafety(m.simulator.monitor(), m.world, m.explorer, j);
            summariseIterations(m.explorer.iterations(), j);
            j["mapping_time_ms"] = timeQuantiles(m.explorer.mappingTimes());
            j["time_to_coverage_s"] = m.log.milestones(false);
            j["time_to_viewable_coverage_s"] = m.log.milestones(true);
            j["start"] = {m.world.start.x(), m.world.start.y(), m.world.start.z()};
            j["start_note"] = m.world.startNote;
            j["world_notes"] = m.world.notes;
            const double wall =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
            j["wall_time_s"] = wall;
            j["real_time_factor"] = wall > 0 ? m.simulator.time() / wall : 0.0;
            j["peak_rss_mb"] = peakRssMb();
            return j;
        }

        /// summary.json, map.bt, the roadmap, the mission log's files and the replay.
        void writeOutputs(const Mission &m, const nlohmann::json &summary,
                          const ReplayRecorder *replay)
        {
            const std::string &dir = m.cfg.outDir;
            writeFileChecked(dir + "/summary.json",
                             [&](std::ostream &out) { out << summary.dump(2) << "\n"; });
            m.map.save(dir + "/map.bt");
            if (m.cfg.roadmapGraphml)
            {
                ompl::base::PlannerData data(m.si);
                m.explorer.planner()->getPlannerData(data);
                writeFileChecked(dir + "/roadmap.graphml",
                                 [&](std::ostream &out) { data.printGraphML(out); });
            }
            m.log.write(m.world, m.explorer, m.map, m.simulator.time());
            if (replay != nullptr)
                replay->write(dir + "/replay.json");
        }
    }  // namespace

    EpisodeResult runEpisode(const EpisodeConfig &cfg, const ProgressCallback &onProgress)
    {
        cfg.validate();
        const bool write = !cfg.outDir.empty();
        if (cfg.replayEvery > 0 && !write)
            throw InvalidInput(
                "run.replay_every (--replay) writes replay.json into run.out "
                "(--out): name a folder");
        if (write)
            requireWritableOutputs(cfg.outDir);
        const auto wall0 = std::chrono::steady_clock::now();
        const EpisodeWorld ew = loadEpisodeWorld(cfg);
        const sim::World &world = ew.world;
        sim::GroundTruth truth(world, groundTruthParams(world, cfg));
        truth.computeRobotReach(world.start, robotReach(world, cfg));
        const Reference reference = makeReference(truth, world, cfg);

        MapParams mp = cfg.map;
        mp.bounds = world.bounds;
        auto map = std::make_shared<OccupancyMap>(mp);
        ompl::base::SpaceInformationPtr si =
            std::make_shared<ompl::base::SpaceInformation>(ew.space);
        validity::installOctomapValidity(si, map, cfg.robot, cfg.unknown);
        si->setup();
        exploration::Explorer explorer(map, si, makePlanner(cfg, si, map), explorerParams(cfg));
        sim::SimulatorParams sp = cfg.simulator;
        sp.robotHalfExtents = cfg.robot.halfExtents();
        sim::Simulator simulator(world, sp);

        MissionLog log(cfg, onProgress, simulator.uav().position());
        if (write)
            writeProvenance(cfg);
        std::optional<ReplayRecorder> replay;
        if (cfg.replayEvery > 0)
            replay.emplace(*map, nlohmann::json{{"world", cfg.world},
                                                {"planner", plannerLabel(cfg)},
                                                {"seed", cfg.seed},
                                                {"time_limit", cfg.timeLimit}});
        flyMission(cfg, world, truth, *map, explorer, simulator, log, replay ? &*replay : nullptr);

        const Mission mission{cfg, world, truth, *map, si, explorer, simulator, log};
        EpisodeResult result{summarise(mission, reference, wall0), log.progressSamples()};
        if (write)
            writeOutputs(mission, result.summary, replay ? &*replay : nullptr);
        return result;
    }
}  // namespace hire::episode
