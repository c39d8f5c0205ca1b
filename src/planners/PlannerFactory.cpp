#include "hire/planners/PlannerFactory.h"

#include "hire/planners/hire/HIRE.h"

namespace hire::planners
{
    std::vector<std::string> explorationPlannerNames()
    {
        return {"hire", "hire-uniform"};
    }

    ompl::base::PlannerPtr makeExplorationPlanner(const std::string &name,
                                                  const ompl::base::SpaceInformationPtr &si,
                                                  const std::shared_ptr<const OccupancyMap> &map,
                                                  int seed)
    {
        if (name == "hire" || name == "hire-uniform")
        {
            auto p = std::make_shared<HIRE>(si, map);
            p->hireParams().seed = seed;
            // The ablation of the paper's main idea: no heuristic frontier stage, uniform local and
            // global sampling only.
            p->hireParams().heuristicSampling = name == "hire";
            if (name == "hire-uniform")
                p->setName("HIRE-uniform");
            return p;
        }
        std::string known;
        for (const std::string &n : explorationPlannerNames())
            known += (known.empty() ? "" : ", ") + n;
        throw InvalidInput("unknown planner '" + name + "' (known: " + known + ")");
    }
}  // namespace hire::planners
