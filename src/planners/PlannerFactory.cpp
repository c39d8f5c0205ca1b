#include "hire/planners/PlannerFactory.h"

#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <algorithm>

#include "hire/planners/frontier/FrontierExploration.h"
#include "hire/planners/hire/HIRE.h"
#include "hire/planners/nbvp/NBVP.h"
#include "hire/planners/tour/TourExploration.h"

namespace hire::planners
{
    namespace
    {
        bool listed(const std::vector<std::string> &names, const std::string &name)
        {
            return std::find(names.begin(), names.end(), name) != names.end();
        }

        InvalidInput unknownName(const std::string &name, const std::vector<std::string> &known,
                                 const std::string &what = "")
        {
            std::string list;
            for (const std::string &n : known)
                list += (list.empty() ? "" : ", ") + n;
            return InvalidInput((what.empty() ? "" : what + ": ") + "unknown planner '" + name +
                                "' (known: " + list + ")");
        }
    }  // namespace

    void requirePlannerName(const std::string &name, const std::vector<std::string> &known,
                            const std::string &what)
    {
        if (!listed(known, name))
            throw unknownName(name, known, what);
    }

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
                // voxels a reached view did not see, the tour order over goal regions and its
                // local goals first, rays stopped at surface gaps, shortcuts between the path's
                // nodes, the threshold calibrated by the goals' outcomes). The defect fixes stay
                // (docs/design.md).
                p->setName("HIRE-paper");
                p->hireParams().nearCandidates = 0;
                p->hireParams().reconnectFailures = 0;
                p->hireParams().forgetUnseen = false;
                p->hireParams().tourOrder = false;
                p->hireParams().tourLocalRadius = 0.0;
                p->hireParams().pathShortcut = false;
                p->hireParams().gainCalibrationWindow = 0;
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
        throw unknownName(name, explorationPlannerNames());
    }

    std::vector<std::string> queryPlannerNames()
    {
        return {"hire", "prm", "lazyprm", "rrtconnect", "rrtstar"};
    }

    ompl::base::PlannerPtr makeQueryPlanner(const std::string &name,
                                            const ompl::base::SpaceInformationPtr &si,
                                            const std::shared_ptr<const OccupancyMap> &map,
                                            int seed)
    {
        namespace og = ompl::geometric;
        if (name == "hire")
            return makeExplorationPlanner(name, si, map, seed);
        if (name == "prm")
            return std::make_shared<og::PRM>(si);
        if (name == "lazyprm")
            return std::make_shared<og::LazyPRM>(si);
        if (name == "rrtconnect")
            return std::make_shared<og::RRTConnect>(si);
        if (name == "rrtstar")
            return std::make_shared<og::RRTstar>(si);
        throw unknownName(name, queryPlannerNames());
    }

    ompl::base::PlannerAllocator allocator(const std::string &name,
                                           std::shared_ptr<const OccupancyMap> map, int seed)
    {
        if (listed(explorationPlannerNames(), name))
            return [name, map, seed](const ompl::base::SpaceInformationPtr &si)
            { return makeExplorationPlanner(name, si, map, seed); };
        if (listed(queryPlannerNames(), name))
            return [name, map, seed](const ompl::base::SpaceInformationPtr &si)
            { return makeQueryPlanner(name, si, map, seed); };
        std::vector<std::string> known = explorationPlannerNames();
        for (const std::string &n : queryPlannerNames())
            if (!listed(known, n))
                known.push_back(n);
        throw unknownName(name, known);
    }
}  // namespace hire::planners
