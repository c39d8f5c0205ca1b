#include "hire/planners/hire/InformationGainRateObjective.h"

#include <cmath>

#include "hire/spaces/PositionYawStateSpace.h"

namespace hire::planners
{
    using spaces::PositionYawStateSpace;

    InformationGainRateObjective::InformationGainRateObjective(
        const ompl::base::SpaceInformationPtr &si, GainFunction gain, double maxVelocity,
        double maxYawRate)
        : ompl::base::OptimizationObjective(si),
          gain_(std::move(gain)),
          maxVelocity_(maxVelocity),
          maxYawRate_(maxYawRate)
    {
        requireInRange(maxVelocity, 0.01, 20, "objective max velocity (m/s)");
        requireInRange(maxYawRate, 0.01, 20, "objective max yaw rate (rad/s)");
        if (!gain_)
            throw InvalidInput("InformationGainRateObjective needs a gain function");
        description_ = "Information gain rate (time cost)";
    }

    ompl::base::Cost InformationGainRateObjective::stateCost(const ompl::base::State *) const
    {
        return identityCost();
    }

    ompl::base::Cost InformationGainRateObjective::motionCost(const ompl::base::State *s1,
                                                              const ompl::base::State *s2) const
    {
        const double length =
            (PositionYawStateSpace::position(s2) - PositionYawStateSpace::position(s1)).norm();
        const double turn = std::abs(std::remainder(
            PositionYawStateSpace::yaw(s2) - PositionYawStateSpace::yaw(s1), 2.0 * M_PI));
        return ompl::base::Cost(segmentTime(length, turn, maxVelocity_, maxYawRate_));
    }

    double InformationGainRateObjective::executionTime(
        const ompl::geometric::PathGeometric &path) const
    {
        double t = 0.0;
        for (std::size_t i = 1; i < path.getStateCount(); ++i)
            t += motionCost(path.getState(i - 1), path.getState(i)).value();
        return t;
    }

    double InformationGainRateObjective::score(const ompl::geometric::PathGeometric &path,
                                               double minTime) const
    {
        double gain = 0.0;
        for (std::size_t i = 0; i < path.getStateCount(); ++i)
            gain += gain_(PositionYawStateSpace::position(path.getState(i)),
                          PositionYawStateSpace::yaw(path.getState(i)));
        return gain / std::max(minTime, executionTime(path));
    }
}  // namespace hire::planners
