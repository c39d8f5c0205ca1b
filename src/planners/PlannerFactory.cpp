#include "hire/planners/PlannerFactory.h"

#include "hire/planners/frontier/FrontierExploration.h"
#include "hire/planners/hire/HIRE.h"
#include "hire/planners/nbvp/NBVP.h"
#include "hire/planners/tour/TourExploration.h"

namespace hire::planners
{
    std::vector<std::string> explorationPlannerNames()
    {
        return {"hire", "hire-paper", "hire-uniform", "nbvp", "frontier", "tour"};
    }

    ompl::base::PlannerPtr makeExplorationPlanner(const std::string &name,
                                                  const ompl::base::SpaceInformationPtr &si,
                                                  const std::shared_ptr<const OccupancyMap> &map,
                                                  int seed)
    {
        if (name == "hire" || name == "hire-paper" || name == "hire-uniform")
        {
            auto p = std::make_shared<HIRE>(si, map);
            p->hireParams().seed = seed;
            // The ablation of the paper's main idea: no heuristic frontier stage, uniform local and
            // global sampling only.
            p->hireParams().heuristicSampling = name != "hire-uniform";
            if (name == "hire-uniform")
                p->setName("HIRE-uniform");
            if (name == "hire-paper")
            {
                // Alg. 1, Alg. 2 and eq. 2 as the paper writes them: none of our additions
                // (goals nearest along the roadmap, the start component's expansion, forgetting
                // voxels a reached view did not see, the tour order over goal regions, rays stopped
                // at surface gaps). The defect fixes stay (docs/design.md).
                p->setName("HIRE-paper");
                p->hireParams().nearCandidates = 0;
                p->hireParams().reconnectFailures = 0;
                p->hireParams().forgetUnseen = false;
                p->hireParams().tourOrder = false;
                p->gainParams().surfaceGapDepth = 0;
            }
            return p;
        }
        // The baselines HIRE is compared against (issue 6). The frontier and tour planners draw
        // nothing at random, so the seed only matters to NBVP.
        if (name == "nbvp")
        {
            auto p = std::make_shared<NBVP>(si, map);
            p->nbvpParams().seed = seed;
            return p;
        }
        if (name == "frontier")
            return std::make_shared<FrontierExploration>(si, map);
        if (name == "tour")
            return std::make_shared<TourExploration>(si, map);
        std::string known;
        for (const std::string &n : explorationPlannerNames())
            known += (known.empty() ? "" : ", ") + n;
        throw InvalidInput("unknown planner '" + name + "' (known: " + known + ")");
    }
}  // namespace hire::planners
