#ifndef HIRE_PLANNERS_HIRE_INFORMATIVE_VIEW_GOAL_H
#define HIRE_PLANNERS_HIRE_INFORMATIVE_VIEW_GOAL_H

#include <ompl/base/Goal.h>
#include <functional>

namespace hire::planners
{
    /**
     * The exploration query: "reach the most informative reachable view". A state satisfies it when
     * its best-yaw information gain (paper eq. 2) is at least minGain; distance is how far below.
     * HIRE recognises this goal and answers it with Alg. 2; the gain function is the planner's
     * (or any the user supplies).
     */
    class InformativeViewGoal : public ompl::base::Goal
    {
    public:
        using GainFunction = std::function<double(const ompl::base::State *)>;

        InformativeViewGoal(const ompl::base::SpaceInformationPtr &si, GainFunction gain,
                            double minGain)
            : ompl::base::Goal(si), gain_(std::move(gain)), minGain_(minGain)
        {
            type_ = ompl::base::GOAL_ANY;
        }

        bool isSatisfied(const ompl::base::State *st) const override
        {
            double d;
            return isSatisfied(st, &d);
        }
        bool isSatisfied(const ompl::base::State *st, double *distance) const override
        {
            const double g = gain_ ? gain_(st) : 0.0;
            if (distance != nullptr)
                *distance = std::max(0.0, minGain_ - g);
            return g >= minGain_;
        }
        double minGain() const { return minGain_; }

    private:
        GainFunction gain_;
        double minGain_;
    };
}  // namespace hire::planners

#endif
