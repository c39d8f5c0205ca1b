#ifndef HIRE_PLANNERS_PLANNER_FACTORY_H
#define HIRE_PLANNERS_PLANNER_FACTORY_H

#include <ompl/base/Planner.h>
#include <memory>
#include <string>
#include <vector>

#include "hire/map/OccupancyMap.h"

namespace hire::planners
{
    /// Names accepted by makeExplorationPlanner (hire, hire-paper, hire-uniform, and the
    /// baselines).
    std::vector<std::string> explorationPlannerNames();

    /// Allocates the exploration planner called name in si, reading map, seeded with seed. Every
    /// planner returned implements ExplorationPlanner. Throws InvalidInput for an unknown name,
    /// listing the known ones.
    ompl::base::PlannerPtr makeExplorationPlanner(const std::string &name,
                                                  const ompl::base::SpaceInformationPtr &si,
                                                  const std::shared_ptr<const OccupancyMap> &map,
                                                  int seed);
}  // namespace hire::planners

#endif
