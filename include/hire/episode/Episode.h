#ifndef HIRE_EPISODE_EPISODE_H
#define HIRE_EPISODE_EPISODE_H

#include <array>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "hire/exploration/Explorer.h"
#include "hire/map/OccupancyMap.h"
#include "hire/sim/GroundTruth.h"
#include "hire/sim/ReferenceTour.h"
#include "hire/sim/Simulator.h"
#include "hire/sim/WorldLoader.h"

namespace hire::episode
{
    /// One exploration episode as `hire_explore` runs it (README): world, planner, seed,
    /// the parameters of every layer, and where to write.
    struct EpisodeConfig
    {
        std::string world{"corridor"};
        std::string planner{"hire"};
        /// summary.json's name of the planner: a variant's label (PlannerVariant, its
        /// overrides in plannerParams); empty: planner.
        std::string plannerLabel;
        int seed{1};
        std::optional<Vec3> start;
        double timeLimit{1800.0};    ///< simulated seconds, (0, 1e6]
        double controlPeriod{0.05};  ///< exploration loop period (s), [dt, 1]
        double progressPeriod{1.0};  ///< coverage sampling period (s), [0.1, 600]
        double pictureEvery{0.0};    ///< picture period (s); 0 = only at the end
        double videoEvery{0.0};  ///< exploration.avi frame period (simulated s), [0, 1e6]; 0: none
        double videoFps{10.0};   ///< its playback rate, [1, 120]
        std::string outDir;      ///< empty: write nothing
        bool pictures{true};
        /// Compute the known-map reference tour (sim::ReferenceTour) for summary.json's
        /// reference_length_m and efficiency; about 0.5 s on the corridor, 2 s on the office.
        bool referenceTour{true};
        /// Write roadmap.graphml: the planner's final ompl::base::PlannerData as GraphML
        /// (HIRE's roadmap with each node's best gain as its tag, NBVP's tree, the frontier
        /// planners' views).
        bool roadmapGraphml{false};
        /// replay.json frame period (simulated s), [0, 600]; 0: no replay. The browser replay
        /// (scripts/view, docs/replay.md) plays it.
        double replayEvery{0.0};
        MapParams map;  ///< bounds are taken from the world
        validity::CollisionBox robot;
        UnknownPolicy unknown{UnknownPolicy::Occupied};
        /// In worlds with a floor, planned states keep the robot box at least this far above it
        /// (m), [0, 5]: the state space's lower z bound. A UAV braking from a descent overshoots
        /// its reference; without it roadmap nodes touch the floor.
        double floorClearance{0.3};
        exploration::ExplorerParams explorer;
        sim::SimulatorParams simulator;
        sim::WorldOptions worldOptions;
        /// Planner parameters by OMPL name (ompl::base::ParamSet), applied after allocation.
        std::vector<std::pair<std::string, std::string>> plannerParams;
        void validate() const;
        /// Keys, ranges and meanings of the run's own fields (the "run" section of a
        /// configuration file, ConfigFile.h).
        static const ParamTable<EpisodeConfig> &table();
    };

    /// The coverages whose first crossing summary.json reports (`time_to_coverage_s`) and the
    /// coverage picture marks: the 0.5 / 0.9 / 0.95, and 0.99, where the planners'
    /// different completion rules (HIRE: no view above min_information_gain; the frontier
    /// baselines: no frontier cluster) do not yet count.
    inline constexpr std::array<double, 4> kCoverageMilestones{0.5, 0.9, 0.95, 0.99};

    /// A sample of the mission's progress over simulated time (the exploration-rate curves).
    struct ProgressSample
    {
        double time{0};
        double coverage{0};
        double exploredVolume{0};
        double trajectoryLength{0};
        /// Coverage of what the planner's box can reach and see (GroundTruth::viewableCoverage).
        double viewableCoverage{0};
    };

    struct EpisodeResult
    {
        nlohmann::json summary;  ///< the summary.json contract
        std::vector<ProgressSample> progress;
    };

    /// Called at every progress sample (for progress bars).
    using ProgressCallback = std::function<void(const ProgressSample &, double timeLimit)>;

    /// The planner's state-space bounds: the world's bounds, raised above its floor (when it has
    /// one) by the robot's half height plus EpisodeConfig::floorClearance, unless that leaves no
    /// room to fly, and lowered from their top by the planner's box half height (robot +
    /// planning margin), unless that leaves none.
    Box3 planningBounds(const sim::World &world, const EpisodeConfig &config);

    /// The one range of the sensor model: the simulated camera's range, or
    /// explorer.depth_max_range when that is shorter. The map clears no-return pixels to it (a
    /// longer clearing range would mark free what the camera cannot see), the planners' view
    /// model counts to it, and the viewable space and the reference tour are of it.
    double sensorRange(const EpisodeConfig &config);

    /// The exploration loop's parameters: config.explorer with depth_max_range = sensorRange().
    exploration::ExplorerParams explorerParams(const EpisodeConfig &config);

    /// The episode's planner: config.planner with config.plannerParams applied (InvalidInput
    /// naming a refused one) and the simulated camera's fields of view and sensorRange() as its
    /// view model (ExplorationPlanner::setCameraModel).
    ompl::base::PlannerPtr makePlanner(const EpisodeConfig &config,
                                       const ompl::base::SpaceInformationPtr &si,
                                       const std::shared_ptr<const OccupancyMap> &map);

    /// The robot summary.json's viewable figures are of (sim::GroundTruth::computeRobotReach):
    /// the planner's box (robot + planning margin), its centre within planningBounds(), the
    /// camera's range as the map uses it.
    sim::RobotReachParams robotReach(const sim::World &world, const EpisodeConfig &config);

    /// The camera summary.json's reference tour is of (sim::ReferenceTour): the simulated
    /// camera's fields of view, its range as the map uses it (as robotReach()); the rest are
    /// ReferenceTourParams' defaults.
    sim::ReferenceTourParams referenceTour(const EpisodeConfig &config);

    /// summary.json's fields that measure the machine (wall clock, planner times, budget hits
    /// under load, memory), not the mission: left out wherever two runs of one mission are
    /// compared (scripts/compare-missions keeps the same list).
    const std::vector<std::string> &machineFields();

    /// Runs one episode in the simulator and, when outDir is set, writes summary.json, map.bt,
    /// trajectory.csv, progress.csv, pictures and, with replayEvery, replay.json there. Throws
    /// InvalidInput for bad configuration or world files.
    EpisodeResult runEpisode(const EpisodeConfig &config,
                             const ProgressCallback &onProgress = nullptr);
}  // namespace hire::episode

#endif
