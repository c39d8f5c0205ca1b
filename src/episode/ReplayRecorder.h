#ifndef HIRE_EPISODE_REPLAY_RECORDER_H
#define HIRE_EPISODE_REPLAY_RECORDER_H

// Internal to hire_episode (not installed): the episode's replay.json (docs/replay.md).
#include <array>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "hire/exploration/Explorer.h"
#include "hire/map/OccupancyMap.h"
#include "hire/sim/UavModel.h"
#include "hire/sim/World.h"

namespace hire::episode
{
    /**
     * Records what the browser replay (web/replay) plays: one frame every period of simulated
     * time with the UAV's pose, the occupied voxels the map gained and lost since the frame
     * before, the number of known voxels, the people, and, when they changed, the path being
     * flown, the frontier circles and the planner's roadmap (its ompl::base::PlannerData, so
     * every planner's graph: HIRE's roadmap, NBVP's tree, the baselines' views).
     *
     * Every layer is a set written as the changes between frames, so that the file grows with
     * what happened, not with the mission's length times the map's size, and the page can step
     * backwards by undoing a frame. Voxels are the map grid's linear indices (x fastest, then
     * y, then z), roadmap nodes ids the recorder gives each new position (to the millimetre).
     * Reading the map and the planner changes neither: a mission with a replay is the mission
     * without one.
     */
    class ReplayRecorder
    {
    public:
        /// header: what the replay is of (world, planner, seed), written first in the file.
        ReplayRecorder(const OccupancyMap &map, nlohmann::json header);

        /// One frame at t; the caller calls it every period and once at the mission's end.
        void frame(double t, const sim::UavModel &uav, const sim::World &world,
                   const exploration::Explorer &explorer);

        /// replay.json into path (through writeFileChecked).
        void write(const std::string &path) const;

    private:
        using Edge = std::pair<int, int>;
        void mapChanges(nlohmann::json &frame);
        void roadmapChanges(const exploration::Explorer &explorer, nlohmann::json &frame);
        int nodeId(const Vec3 &p, nlohmann::json &added);

        const OccupancyMap &map_;
        nlohmann::json header_;
        nlohmann::json frames_ = nlohmann::json::array();
        std::vector<std::uint8_t> occupied_;          ///< per grid voxel, at the last frame
        std::size_t occupiedCount_{0};                ///< replay.json's occupied_voxels
        std::map<std::array<long, 3>, int> nodeIds_;  ///< position (mm) -> node id
        std::set<Edge> edges_;                        ///< the roadmap at the last frame
        nlohmann::json path_, frontiers_;             ///< as last written
    };
}  // namespace hire::episode

#endif
