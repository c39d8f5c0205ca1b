#ifndef HIRE_PLANNERS_TOUR_TOUR_SOLVER_H
#define HIRE_PLANNERS_TOUR_TOUR_SOLVER_H

#include <ompl/base/PlannerTerminationCondition.h>
#include <Eigen/Core>
#include <vector>

namespace hire::planners
{
    /**
     * The global tour of the tour-based baseline (FUEL's global tour, TARE's global TSP): an open
     * path that starts at node 0 (the robot) and visits every other node once, minimising the
     * summed cost (path lengths through free space). Built by nearest-neighbour construction and
     * improved by 2-opt segment reversals until no reversal shortens it, maxPasses sweeps were
     * made or ptc fired. Deterministic (ties go to the lower index).
     */
    class TourSolver
    {
    public:
        /// cost: square, symmetric, finite, non-negative (throws InvalidInput otherwise);
        /// maxPasses in [0, 1e6]. Returns the visiting order, starting with 0.
        static std::vector<int> solve(const Eigen::MatrixXd &cost, int maxPasses,
                                      const ompl::base::PlannerTerminationCondition &ptc);
        /// Summed cost of consecutive nodes of order.
        static double length(const Eigen::MatrixXd &cost, const std::vector<int> &order);
        /// Nearest-neighbour construction only.
        static std::vector<int> nearestNeighbour(const Eigen::MatrixXd &cost);
    };
}  // namespace hire::planners

#endif
