#ifndef HIRE_PLANNERS_PLANNER_FACTORY_H
#define HIRE_PLANNERS_PLANNER_FACTORY_H

#include <ompl/base/Planner.h>
#include <memory>
#include <string>
#include <vector>

#include "hire/map/OccupancyMap.h"

namespace hire::planners
{
    /// The one table of planner names every tool reads. Exploration planners (hire, hire-paper,
    /// hire-uniform, and the baselines nbvp, frontier, tour) implement ExplorationPlanner;
    /// query planners answer point-to-point queries in a known map (hire, whose roadmap answers
    /// a plain goal state, and OMPL's prm, lazyprm, rrtconnect, rrtstar).
    std::vector<std::string> explorationPlannerNames();
    std::vector<std::string> queryPlannerNames();

    /// Throws InvalidInput ("what: unknown planner 'x' (known: ...)", what omitted when empty)
    /// unless name is one of known: a tool's check of its options before any work.
    void requirePlannerName(const std::string &name, const std::vector<std::string> &known,
                            const std::string &what = "");

    /// Allocates the exploration planner called name in si, reading map, seeded with seed. Every
    /// planner returned implements ExplorationPlanner. Throws InvalidInput for an unknown name,
    /// listing the known ones.
    ompl::base::PlannerPtr makeExplorationPlanner(const std::string &name,
                                                  const ompl::base::SpaceInformationPtr &si,
                                                  const std::shared_ptr<const OccupancyMap> &map,
                                                  int seed);

    /// Allocates the query planner called name (queryPlannerNames) in si; map and seed are read
    /// by hire only (OMPL's planners draw from OMPL's own seeded RNG). Throws InvalidInput for
    /// an unknown name, listing the known ones.
    ompl::base::PlannerPtr makeQueryPlanner(const std::string &name,
                                            const ompl::base::SpaceInformationPtr &si,
                                            const std::shared_ptr<const OccupancyMap> &map,
                                            int seed);

    /// An OMPL planner allocator for name, an exploration or a query planner, for
    /// ompl::geometric::SimpleSetup::setPlannerAllocator and
    /// ompl::tools::Benchmark::addPlannerAllocator: each call builds a fresh planner in the
    /// SpaceInformation it is given, reading map, seeded with seed. The name is checked here
    /// (InvalidInput), not at the first call.
    ompl::base::PlannerAllocator allocator(const std::string &name,
                                           std::shared_ptr<const OccupancyMap> map, int seed);
}  // namespace hire::planners

#endif
