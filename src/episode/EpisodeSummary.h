#ifndef HIRE_EPISODE_EPISODE_SUMMARY_H
#define HIRE_EPISODE_EPISODE_SUMMARY_H

// Internal to hire_episode (not installed): the parts of summary.json runEpisode assembles.
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "hire/episode/Episode.h"
#include "hire/exploration/Explorer.h"
#include "hire/sim/CollisionMonitor.h"
#include "hire/sim/GroundTruth.h"
#include "hire/sim/ReferenceTour.h"

namespace hire::episode
{
    /// The known-map reference tour (sim::ReferenceTour, docs/benchmarks.md) and the
    /// wall time it took: an approximation of a short tour that sees the viewable space,
    /// not a bound.
    struct Reference
    {
        std::optional<sim::ReferenceTour> tour;
        double seconds{0.0};
    };

    /// The planner's iterations in the summary: counts by reason and status, timings,
    /// the spline fraction and the wall-clock safety nets that stopped work.
    /// {median, p95, max} of durations (ms; 0 for none), as summary.json's *_time_ms give them.
    nlohmann::json timeQuantiles(const std::vector<double> &ms);

    void summariseIterations(const std::vector<exploration::IterationRecord> &records,
                             nlohmann::json &j);
    /// Contacts and clearances (sim::CollisionMonitor) and the people module's counters.
    void summariseSafety(const sim::CollisionMonitor &monitor, const sim::World &world,
                         const exploration::Explorer &explorer, nlohmann::json &j);
    /// Occupied voxels of the map's grid (summary.json's occupied_voxels, the replay's count).
    std::size_t occupiedVoxels(const OccupancyMap &map);

    /// Coverage of the final map against the ground truth, what it holds free wrongly, the
    /// flight, and the efficiency against the reference (null without one).
    void summariseCoverage(const ProgressSample &last, const sim::GroundTruth &truth,
                           const OccupancyMap &map, const Reference &reference, double flownLength,
                           nlohmann::json &j);
}  // namespace hire::episode

#endif
