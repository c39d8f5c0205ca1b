#ifndef HIRE_EPISODE_BENCHMARK_QUERIES_H
#define HIRE_EPISODE_BENCHMARK_QUERIES_H

#include <ompl/base/SpaceInformation.h>
#include <cstdint>
#include <vector>

#include "hire/core/Types.h"

namespace hire::episode
{
    /// Point-to-point queries of the roadmap benchmark (with a GoalState, HIRE's
    /// roadmap answers them next to PRM, LazyPRM, RRTConnect, RRT*).
    struct QueryParams
    {
        int count{30};            ///< queries (= runs per planner), [1, 100000]
        double minDistance{3.0};  ///< straight-line start-goal distance (m), [0, 1e4]
        /// Lattice step of the reachability search (m), [0.05, 1]. Neighbouring lattice states are
        /// both valid boxes; a step below the robot box's smallest edge (0.3 m, paper Table I)
        /// leaves no gap between them. Default 0.2 m (twice the map resolution).
        double gridStep{0.2};
        /// How far from the given origin a free lattice state is searched (m), [0, 10].
        double originSearchRadius{1.0};
        int attemptsPerQuery{1000};  ///< draws per query before giving up, [1, 1e6]
        std::uint64_t seed{1};       ///< same seed -> same queries
        void validate() const;
    };

    struct PointQuery
    {
        Vec3 start, goal;
        double startYaw{0}, goalYaw{0};
    };

    /// Positions of the lattice (step params.gridStep, anchored at the nearest valid lattice state
    /// to origin) reachable from there by 6-connected steps between valid states of si (known
    /// free space under the OctoMap validity checker): the free component the robot flew in.
    /// Throws InvalidInput when no valid state lies within originSearchRadius of origin.
    std::vector<Vec3> reachableFreePositions(const ompl::base::SpaceInformationPtr &si,
                                             const Vec3 &origin, const QueryParams &params);

    /// params.count seeded start/goal pairs drawn uniformly from reachable (distinct points at
    /// least minDistance apart, yaws uniform in [-pi, pi)). Throws InvalidInput when a pair cannot
    /// be found in attemptsPerQuery draws.
    std::vector<PointQuery> makePointQueries(const std::vector<Vec3> &reachable,
                                             const QueryParams &params);
}  // namespace hire::episode

#endif
