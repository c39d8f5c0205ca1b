#ifndef HIRE_PLANNERS_HIRE_INFORMATION_GAIN_RATE_OBJECTIVE_H
#define HIRE_PLANNERS_HIRE_INFORMATION_GAIN_RATE_OBJECTIVE_H

#include <ompl/base/OptimizationObjective.h>
#include <ompl/geometric/PathGeometric.h>
#include <algorithm>
#include <functional>

#include "hire/core/Types.h"

namespace hire::planners
{
    /**
     * Information-gain rate (paper IV-D, eq. 3) as an OMPL OptimizationObjective.
     *
     * Maximising a sum of gains over a graph with cycles is not a shortest-path problem, so this
     * objective splits the score the way Alg. 2 uses it: the cost OMPL planners minimise is the
     * estimated execution time t (per motion the larger of length / v_max and |yaw change| /
     * yaw_rate_max), and score(path) = sum_i IG(state_i, yaw_i) / t ranks whole candidate paths.
     * Used by HIRE's path selection and by the benchmark to score any planner's path the same way.
     */
    class InformationGainRateObjective : public ompl::base::OptimizationObjective
    {
    public:
        /// IG of a view from position p at yaw (voxels).
        using GainFunction = std::function<double(const Vec3 &p, double yaw)>;

        InformationGainRateObjective(const ompl::base::SpaceInformationPtr &si, GainFunction gain,
                                     double maxVelocity = 1.0, double maxYawRate = 0.8);

        ompl::base::Cost stateCost(const ompl::base::State *s) const override;
        ompl::base::Cost motionCost(const ompl::base::State *s1,
                                    const ompl::base::State *s2) const override;

        /// Estimated time (s) of one motion: the UAV turns while it flies, so the larger of the
        /// translation and the turning time. Shared with HIRE's Alg. 2 scoring.
        static double segmentTime(double length, double turn, double maxVelocity, double maxYawRate)
        {
            return std::max(length / maxVelocity, turn / maxYawRate);
        }

        /// Estimated time (s) to execute the path.
        double executionTime(const ompl::geometric::PathGeometric &path) const;
        /// S = sum of IG at each state's yaw / execution time (voxels per second).
        double score(const ompl::geometric::PathGeometric &path, double minTime = 0.1) const;

    private:
        GainFunction gain_;
        double maxVelocity_;
        double maxYawRate_;
    };
}  // namespace hire::planners

#endif
