#include "EpisodeSummary.h"

#include <algorithm>
#include <cmath>

namespace hire::episode
{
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
    }  // namespace

    nlohmann::json timeQuantiles(const std::vector<double> &ms)
    {
        return {{"median", percentile(ms, 0.5)},
                {"p95", percentile(ms, 0.95)},
                {"max", percentile(ms, 1.0)}};
    }

    void summariseIterations(const std::vector<exploration::IterationRecord> &records,
                             nlohmann::json &j)
    {
        std::vector<double> plannerMs, frontier, roadmap, pruneIg, pathTraj;
        int splines = 0, plans = 0, budgetHits = 0;
        double backtrack = 0.0;  // flown back over earlier flight (IterationRecord)
        nlohmann::json reasons = nlohmann::json::object(), statuses = nlohmann::json::object();
        for (const auto &r : records)
        {
            const std::string reason = exploration::toString(r.reason), status = r.status();
            reasons[reason] = reasons.value(reason, 0) + 1;
            statuses[status] = statuses.value(status, 0) + 1;
            budgetHits += int(r.plannerBudgetHit) + r.optimizerBudgetHits;
            if (std::isfinite(r.backtrackLength))
                backtrack += r.backtrackLength;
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
        j["backtrack_length_m"] = backtrack;
        j["planner_time_ms"] = timeQuantiles(plannerMs);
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

    std::size_t occupiedVoxels(const OccupancyMap &map)
    {
        const Eigen::Vector3i n = map.gridSize();
        std::size_t count = 0;
        for (int z = 0; z < n.z(); ++z)
            for (int y = 0; y < n.y(); ++y)
                for (int x = 0; x < n.x(); ++x)
                    count += map.stateAt(Eigen::Vector3i(x, y, z)) == VoxelState::Occupied;
        return count;
    }

    void summariseCoverage(const ProgressSample &last, const sim::GroundTruth &truth,
                           const OccupancyMap &map, const Reference &reference, double flownLength,
                           nlohmann::json &j)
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
        // Walls the map holds free (a sensor model clearing past the camera's range did that).
        j["false_free_voxels"] = truth.falseFreeCount(map);
        j["known_voxels"] = map.knownVoxelCount();
        j["occupied_voxels"] = occupiedVoxels(map);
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
}  // namespace hire::episode
