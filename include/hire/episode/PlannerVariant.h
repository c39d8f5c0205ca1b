#ifndef HIRE_EPISODE_PLANNER_VARIANT_H
#define HIRE_EPISODE_PLANNER_VARIANT_H

#include <string>
#include <utility>
#include <vector>

namespace hire::episode
{
    /**
     * An exploration planner with OMPL parameter overrides, written `base[name=value,...]`
     * (`hire_explore --planner`, `hire_benchmark --planners`): `hire[tour_order=0]` is HIRE with
     * the tour order off. The label is the spec as written (summary.json `planner`, the OMPL log's
     * planner name, the report's rows), so one sweep compares configurations side by side. The
     * overrides are applied before `--param`; their names and values are checked by the planner
     * (episode::plannerParams).
     */
    struct PlannerVariant
    {
        std::string base;  ///< a name of planners::explorationPlannerNames()
        std::vector<std::pair<std::string, std::string>> params;  ///< in the order written

        /// Parses `base` or `base[name=value,...]`. Throws InvalidInput naming the spec for an
        /// unknown base, an empty or unbalanced bracket, an entry without `=`, a name repeated.
        static PlannerVariant parse(const std::string &spec);
        /// `base`, or `base[name=value,...]` in the order written.
        std::string label() const;
        /// A folder name: `hire[tour_order=0,alpha=0.6]` -> `hire.tour_order-0.alpha-0.6`
        /// (letters, digits and `_-.` kept, anything else `_`).
        std::string tag() const;
    };

    /// Splits a comma-separated list of planner specs at the commas outside brackets
    /// (`hire,hire[a=1,b=2],tour` -> three). Empty items are dropped.
    std::vector<std::string> splitPlannerList(const std::string &text);
}  // namespace hire::episode

#endif
