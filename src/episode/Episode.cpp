#include "hire/episode/Episode.h"

#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "hire/episode/Pictures.h"
#include "hire/map/FileAccess.h"
#include "hire/map/GridSize.h"
#include "hire/planners/PlannerFactory.h"
#include "hire/sim/GroundTruth.h"
#include "hire/spaces/PositionYawStateSpace.h"
#include "hire/validity/OctomapMotionValidator.h"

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
        double percentile(std::vector<double> v, double q)
        {
            if (v.empty())
                return 0.0;
            std::sort(v.begin(), v.end());
            const std::size_t k =
                std::min(v.size() - 1, std::size_t(q * double(v.size() - 1) + 0.5));
            return v[k];
        }

        cv::Mat drawPicture(const OccupancyMap &map, const exploration::Explorer &ex,
                            const std::vector<Vec3> &flown, const DynamicObstacles &people,
                            double height)
        {
            PictureLayers layers;
            layers.sliceHeight = height;
            layers.hire = dynamic_cast<const planners::HIRE *>(ex.planner().get());
            layers.planned = ex.currentPath();
            layers.flown = flown;
            layers.people = people;
            return drawTopDown(map, layers);
        }

        /// Through writeFileChecked: cv::imwrite reports no failed write (a full disk).
        void writePng(const std::string &path, const cv::Mat &image)
        {
            std::vector<uchar> png;
            if (!cv::imencode(".png", image, png))
                throw InvalidInput("cannot encode the picture " + path);
            writeFileChecked(path,
                             [&](std::ostream &out) {
                                 out.write(reinterpret_cast<const char *>(png.data()),
                                           std::streamsize(png.size()));
                             });
        }

        void writePicture(const std::string &path, const OccupancyMap &map,
                          const exploration::Explorer &ex, const std::vector<Vec3> &flown,
                          const DynamicObstacles &people, double height)
        {
            writePng(path, drawPicture(map, ex, flown, people, height));
        }

        using TrajectorySample = std::array<double, 8>;  ///< t, x, y, z, yaw, vx, vy, vz
        /// t, id, x, y, z, tracked (0: ground truth, 1: the explorer's track).
        using PersonSample = std::array<double, 6>;

        void writeTrajectory(const std::string &path, const std::vector<TrajectorySample> &rows)
        {
            writeFileChecked(path,
                             [&](std::ostream &out)
                             {
                                 out << "t,x,y,z,yaw,vx,vy,vz\n";
                                 for (const auto &s : rows)
                                     out << s[0] << ',' << s[1] << ',' << s[2] << ',' << s[3] << ','
                                         << s[4] << ',' << s[5] << ',' << s[6] << ',' << s[7]
                                         << '\n';
                             });
        }

        void writePeople(const std::string &path, const std::vector<PersonSample> &rows)
        {
            writeFileChecked(path,
                             [&](std::ostream &out)
                             {
                                 out << "t,id,x,y,z,tracked\n";
                                 for (const auto &r : rows)
                                     out << r[0] << ',' << int(r[1]) << ',' << r[2] << ',' << r[3]
                                         << ',' << r[4] << ',' << int(r[5]) << '\n';
                             });
        }

        void writeIterations(const std::string &path,
                             const std::vector<exploration::IterationRecord> &records)
        {
            writeFileChecked(
                path,
                [&](std::ostream &out)
                {
                    out << "time_s,reason,status,planner_ms,trajectory_ms,spline,reselections,"
                           "goal_x,goal_y,goal_z,goal_gain_m3,gained_m3,flown_m\n";
                    for (const auto &r : records)
                        out << r.time << ',' << exploration::toString(r.reason) << ',' << r.status()
                            << ',' << r.plannerMs << ',' << r.trajectoryMs << ',' << int(r.spline)
                            << ',' << r.reselections << ',' << r.goal.x() << ',' << r.goal.y()
                            << ',' << r.goal.z() << ',' << r.goalGain << ',' << r.gainedVolume
                            << ',' << r.flownLength << '\n';
                });
        }

        void writeProgress(const std::string &path, const std::vector<ProgressSample> &samples)
        {
            writeFileChecked(path,
                             [&](std::ostream &out)
                             {
                                 out << "time_s,coverage,explored_volume_m3,trajectory_length_m\n";
                                 for (const auto &p : samples)
                                     out << p.time << ',' << p.coverage << ',' << p.exploredVolume
                                         << ',' << p.trajectoryLength << '\n';
                             });
        }

        /// The out folder, and every file an episode may write there, checked before the
        /// mission so that its result is not lost at the end to a file that cannot be written.
        void requireWritableOutputs(const std::string &dir)
        {
            requireWritableFolder(dir, "run.out (--out)");
            for (const char *name :
                 {"summary.json", "map.bt", "trajectory.csv", "people.csv", "iterations.csv",
                  "progress.csv", "map.png", "coverage.png", "exploration.avi"})
                requireWritableFile(dir + "/" + name);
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

        /// The known-map reference tour (sim::ReferenceTour, docs/benchmarks.md) and the
        /// wall time it took: an approximation of a short tour that sees the viewable space,
        /// not a bound.
        struct Reference
        {
            std::optional<sim::ReferenceTour> tour;
            double seconds{0.0};
        };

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

        /// What a mission records as it flies: the trajectory, the people, the progress curve
        /// and its milestones, the pictures and the video.
        class MissionLog
        {
        public:
            MissionLog(const EpisodeConfig &cfg, const ProgressCallback &onProgress,
                       const Vec3 &start)
                : cfg_(cfg), onProgress_(onProgress), flown_{start}, nextPicture_(cfg.pictureEvery)
            {
            }

            /// At every control step: the robot's state, the people as they are and as tracked.
            void control(double t, const sim::UavModel &uav, const sim::World &world,
                         const exploration::Explorer &explorer)
            {
                const Vec3 v = uav.velocity();
                samples_.push_back({t, uav.position().x(), uav.position().y(), uav.position().z(),
                                    uav.yaw(), v.x(), v.y(), v.z()});
                if ((uav.position() - flown_.back()).norm() > 0.05)
                    flown_.push_back(uav.position());
                if (world.people.empty())
                    return;
                const DynamicObstacles truthNow = world.peopleAt(t);
                for (std::size_t k = 0; k < truthNow.size(); ++k)
                    people_.push_back({t, double(k), truthNow[k].position.x(),
                                       truthNow[k].position.y(), truthNow[k].position.z(), 0.0});
                for (const DynamicObstacle &p : explorer.people().people())
                {
                    const Vec3 c = p.predict(t);
                    people_.push_back({t, double(p.id), c.x(), c.y(), c.z(), 1.0});
                }
            }

            void progress(const ProgressSample &s)
            {
                for (std::size_t k = 0; k < reached_.size(); ++k)
                {
                    if (!reached_[k] && s.coverage >= kCoverageMilestones[k])
                        reached_[k] = s.time;
                    if (!viewableReached_[k] && s.viewableCoverage >= kCoverageMilestones[k])
                        viewableReached_[k] = s.time;
                }
                progress_.push_back(s);
                if (onProgress_)
                    onProgress_(s, cfg_.timeLimit);
            }

            /// The periodic map pictures and video frames due at t (when writing).
            void draw(double t, const OccupancyMap &map, const exploration::Explorer &explorer,
                      const sim::World &world, double height)
            {
                if (cfg_.pictures && cfg_.pictureEvery > 0 && t >= nextPicture_)
                {
                    nextPicture_ += cfg_.pictureEvery;
                    char name[64];
                    std::snprintf(name, sizeof name, "/map_%04d.png", picture_++);
                    writePicture(cfg_.outDir + name, map, explorer, flown_, world.peopleAt(t),
                                 height);
                }
                if (cfg_.videoEvery <= 0 || t < nextFrame_)
                    return;
                nextFrame_ += cfg_.videoEvery;
                const cv::Mat frame = drawPicture(map, explorer, flown_, world.peopleAt(t), height);
                if (!video_.isOpened() && !video_.open(cfg_.outDir + "/exploration.avi",
                                                       cv::VideoWriter::fourcc('M', 'J', 'P', 'G'),
                                                       cfg_.videoFps, frame.size()))
                    throw InvalidInput("cannot write " + cfg_.outDir + "/exploration.avi");
                video_.write(frame);
            }

            /// time_to_coverage_s / time_to_viewable_coverage_s.
            nlohmann::json milestones(bool viewable) const
            {
                const auto &times = viewable ? viewableReached_ : reached_;
                nlohmann::json out;
                for (std::size_t k = 0; k < times.size(); ++k)
                {
                    char key[16];
                    std::snprintf(key, sizeof key, "%.2g", kCoverageMilestones[k]);
                    out[key] = times[k] ? nlohmann::json(*times[k]) : nlohmann::json(nullptr);
                }
                return out;
            }

            /// The files of the log into cfg.outDir (the summary and the map are the caller's).
            void write(const sim::World &world, const exploration::Explorer &explorer,
                       const OccupancyMap &map, double endTime)
            {
                const std::string &dir = cfg_.outDir;
                writeTrajectory(dir + "/trajectory.csv", samples_);
                if (!world.people.empty())
                    writePeople(dir + "/people.csv", people_);
                writeIterations(dir + "/iterations.csv", explorer.iterations());
                writeProgress(dir + "/progress.csv", progress_);
                if (video_.isOpened())
                {
                    // cv::VideoWriter reports no failed write; an empty file at least is caught.
                    video_.release();
                    std::error_code ec;
                    if (std::filesystem::file_size(dir + "/exploration.avi", ec) == 0 || ec)
                        throw InvalidInput("writing '" + dir + "/exploration.avi' failed");
                }
                if (!cfg_.pictures)
                    return;
                writePicture(dir + "/map.png", map, explorer, flown_, world.peopleAt(endTime),
                             world.start.z());
                std::vector<std::pair<double, double>> tc;
                for (const auto &p : progress_)
                    tc.emplace_back(p.time, p.coverage);
                writePng(dir + "/coverage.png", drawCoverageChart(tc));
            }

            const std::vector<ProgressSample> &progressSamples() const { return progress_; }

        private:
            const EpisodeConfig &cfg_;
            const ProgressCallback &onProgress_;
            std::vector<Vec3> flown_;
            std::vector<TrajectorySample> samples_;
            std::vector<PersonSample> people_;  // the people's tracks
            std::vector<ProgressSample> progress_;
            std::array<std::optional<double>, kCoverageMilestones.size()> reached_,
                viewableReached_;
            double nextPicture_{0.0}, nextFrame_{0.0};
            int picture_{0};
            cv::VideoWriter video_;
        };

        /// The planner's iterations in the summary: counts by reason and status, timings,
        /// the spline fraction and the wall-clock safety nets that stopped work.
        void summariseIterations(const std::vector<exploration::IterationRecord> &records,
                                 nlohmann::json &j)
        {
            std::vector<double> plannerMs, frontier, roadmap, pruneIg, pathTraj;
            int splines = 0, plans = 0, budgetHits = 0;
            nlohmann::json reasons = nlohmann::json::object(), statuses = nlohmann::json::object();
            for (const auto &r : records)
            {
                const std::string reason = exploration::toString(r.reason), status = r.status();
                reasons[reason] = reasons.value(reason, 0) + 1;
                statuses[status] = statuses.value(status, 0) + 1;
                budgetHits += int(r.plannerBudgetHit) + r.optimizerBudgetHits;
                if (r.action == exploration::LoopAction::Spin)
                    continue;
                plannerMs.push_back(r.plannerMs);
                frontier.push_back(r.components.frontierMs);
                roadmap.push_back(r.components.roadmapMs);
                pruneIg.push_back(r.components.pruneGainMs);
                pathTraj.push_back(r.components.pathMs + r.trajectoryMs);
                if (r.trajectoryMs > 0 || r.spline)
                {
                    ++plans;
                    splines += r.spline;
                }
            }
            j["planner_iterations"] = plannerMs.size();
            j["planner_time_ms"] = {{"median", percentile(plannerMs, 0.5)},
                                    {"p95", percentile(plannerMs, 0.95)},
                                    {"max", percentile(plannerMs, 1.0)}};
            j["component_time_ms"] = {{"frontier", percentile(frontier, 0.5)},
                                      {"roadmap", percentile(roadmap, 0.5)},
                                      {"prune_ig", percentile(pruneIg, 0.5)},
                                      {"path_traj", percentile(pathTraj, 0.5)}};
            j["replan_reasons"] = reasons;
            j["planner_statuses"] = statuses;
            j["spline_fraction"] = plans > 0 ? double(splines) / plans : 0.0;
            // A run with budget_hits > 0 depends on the machine's load and need not repeat
            // with the same seed.
            j["budget_hits"] = budgetHits;
        }

        /// Contacts and clearances (sim::CollisionMonitor) and the people module's counters.
        void summariseSafety(const sim::CollisionMonitor &monitor, const sim::World &world,
                             const exploration::Explorer &explorer, nlohmann::json &j)
        {
            j["collisions_static"] = monitor.staticCollisions();
            j["collisions_dynamic"] = monitor.dynamicCollisions();
            j["min_clearance_dynamic_m"] = world.people.empty()
                                               ? nlohmann::json(nullptr)
                                               : nlohmann::json(monitor.minClearanceDynamic());
            j["min_clearance_static_m"] = monitor.minClearanceStatic();
            nlohmann::json events = nlohmann::json::array();
            for (const sim::CollisionEvent &ev : monitor.events())
                events.push_back(
                    {{"time_s", ev.time},
                     {"kind", ev.kind == sim::CollisionEvent::Kind::Static ? "static" : "dynamic"},
                     {"position", {ev.position.x(), ev.position.y(), ev.position.z()}},
                     {"velocity", {ev.velocity.x(), ev.velocity.y(), ev.velocity.z()}}});
            j["collision_events"] = events;
            j["people_escapes"] = explorer.escapes();
            j["people_refuges"] = explorer.refuges();
            j["people_overfly_climbs"] = explorer.overflyClimbs();
            j["people_unfreezes"] = explorer.unfreezes();
            j["people_goal_cooldowns"] = explorer.goalCooldowns();
        }

        /// Coverage against the ground truth, the flight, and the efficiency against the
        /// reference (null without one).
        void summariseCoverage(const ProgressSample &last, const sim::GroundTruth &truth,
                               const Reference &reference, double flownLength, nlohmann::json &j)
        {
            j["coverage"] = last.coverage;
            j["explored_volume_m3"] = last.exploredVolume;
            j["reachable_volume_m3"] = truth.reachableVolume();
            // Coverage of what the planner's box can reach and see
            // (GroundTruth::computeRobotReach), and the free space it can neither enter nor come
            // within camera range of.
            j["coverage_viewable"] = last.viewableCoverage;
            j["viewable_volume_m3"] = truth.viewableVolume();
            j["unviewable_free_m3"] = truth.reachableVolume() - truth.viewableVolume();
            j["trajectory_length_m"] = flownLength;
            nlohmann::json length, views, coverage, seconds, efficiency;  // null without one
            if (reference.tour)
            {
                length = reference.tour->length();
                views = reference.tour->views().size();
                coverage = reference.tour->coverage();
                seconds = reference.seconds;
                if (reference.tour->length() > 0)
                    efficiency = flownLength / reference.tour->length();
            }
            j["reference_length_m"] = length;
            j["reference_views"] = views;
            j["reference_coverage"] = coverage;
            j["reference_time_s"] = seconds;
            j["efficiency"] = efficiency;
        }
        /// The mission: the camera, the loop at the control period and the progress samples on
        /// the simulated clock, until the time limit or the explorer's completion.
        void flyMission(const EpisodeConfig &cfg, const sim::World &world,
                        const sim::GroundTruth &truth, const OccupancyMap &map,
                        exploration::Explorer &explorer, sim::Simulator &simulator, MissionLog &log)
        {
            ReferenceState ref;
            ref.position = simulator.uav().position();
            ref.yaw = simulator.uav().yaw();
            double nextControl = 0.0, nextProgress = 0.0;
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
                if (!cfg.outDir.empty())
                    log.draw(t, map, explorer, world, simulator.uav().position().z());
                simulator.step(ref);
            }
            sampleProgress();
        }
    }  // namespace

    EpisodeResult runEpisode(const EpisodeConfig &cfg, const ProgressCallback &onProgress)
    {
        cfg.validate();
        const bool write = !cfg.outDir.empty();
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
        auto si = std::make_shared<ompl::base::SpaceInformation>(ew.space);
        validity::installOctomapValidity(si, map, cfg.robot, cfg.unknown);
        si->setup();
        exploration::Explorer explorer(map, si, makePlanner(cfg, si, map), explorerParams(cfg));
        sim::SimulatorParams sp = cfg.simulator;
        sp.robotHalfExtents = cfg.robot.halfExtents();
        sim::Simulator simulator(world, sp);

        MissionLog log(cfg, onProgress, simulator.uav().position());
        if (write)
            std::filesystem::create_directories(cfg.outDir);
        flyMission(cfg, world, truth, *map, explorer, simulator, log);

        EpisodeResult result;
        result.progress = log.progressSamples();
        nlohmann::json &j = result.summary;
        j["world"] = cfg.world;
        j["planner"] = cfg.plannerLabel.empty() ? cfg.planner : cfg.plannerLabel;
        j["seed"] = cfg.seed;
        j["completed"] = explorer.complete();
        j["exploration_time_s"] = simulator.time();
        summariseCoverage(result.progress.back(), truth, reference, simulator.uav().flownLength(),
                          j);
        summariseSafety(simulator.monitor(), world, explorer, j);
        summariseIterations(explorer.iterations(), j);
        j["time_to_coverage_s"] = log.milestones(false);
        j["time_to_viewable_coverage_s"] = log.milestones(true);
        j["start"] = {world.start.x(), world.start.y(), world.start.z()};
        j["start_note"] = world.startNote;
        j["world_notes"] = world.notes;
        const double wall =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
        j["wall_time_s"] = wall;
        j["real_time_factor"] = wall > 0 ? simulator.time() / wall : 0.0;
        if (write)
        {
            writeFileChecked(cfg.outDir + "/summary.json",
                             [&](std::ostream &out) { out << j.dump(2) << "\n"; });
            map->save(cfg.outDir + "/map.bt");
            log.write(world, explorer, *map, simulator.time());
        }
        return result;
    }
}  // namespace hire::episode
