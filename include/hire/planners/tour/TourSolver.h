#ifndef HIRE_PLANNERS_TOUR_TOUR_SOLVER_H
#define HIRE_PLANNERS_TOUR_TOUR_SOLVER_H

#include <ompl/base/PlannerTerminationCondition.h>
#include <Eigen/Core>
#include <vector>

#include "hire/core/OpenTour.h"

namespace hire::planners
{
    /**
     * The global tour of the tour-based baseline (FUEL's global tour, TARE's global TSP): an open
     * path that starts at node 0 (the robot) and visits every other node once, minimising the
     * summed cost (path lengths through free space). hire::OpenTour (nearest neighbour + 2-opt)
     * stopped by an OMPL termination condition; see OpenTour for the contract.
     */
    class TourSolver
    {
    public:
        /// cost: square, symmetric, finite, non-negative (throws InvalidInput otherwise);
        /// maxPasses in [0, 1e6]; 2-opt stops early when ptc fires. Returns the visiting order,
        /// starting with 0.
        static std::vector<int> solve(const Eigen::MatrixXd &cost, int maxPasses,
                                      const ompl::base::PlannerTerminationCondition &ptc)
        {
            return OpenTour::solve(cost, maxPasses, [&ptc]() { return bool(ptc); });
        }
        /// Summed cost of consecutive nodes of order.
        static double length(const Eigen::MatrixXd &cost, const std::vector<int> &order)
        {
            return OpenTour::length(cost, order);
        }
        /// Nearest-neighbour construction only.
        static std::vector<int> nearestNeighbour(const Eigen::MatrixXd &cost)
        {
            return OpenTour::nearestNeighbour(cost);
        }
    };
}  // namespace hire::planners

#endif
