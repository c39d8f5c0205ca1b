#ifndef HIRE_CORE_OPEN_TOUR_H
#define HIRE_CORE_OPEN_TOUR_H

#include <Eigen/Core>
#include <functional>
#include <vector>

namespace hire
{
    /**
     * A short open tour over a cost matrix: a path that starts at node 0 and visits every other
     * node once, its end left open, minimising the summed cost. Built by nearest-neighbour
     * construction and improved by 2-opt segment reversals until no reversal shortens it,
     * maxPasses sweeps were made or stop() returned true. A heuristic, not an optimum.
     * Deterministic (ties go to the lower index). Used by the tour-based baseline
     * (planners::TourSolver) and the known-map reference tour (sim::ReferenceTour).
     */
    class OpenTour
    {
    public:
        /// cost: square, symmetric, finite, non-negative (throws InvalidInput otherwise);
        /// maxPasses in [0, 1e6]; stop (may be empty: never) is polled between 2-opt rows.
        /// Returns the visiting order, starting with 0.
        static std::vector<int> solve(const Eigen::MatrixXd &cost, int maxPasses,
                                      const std::function<bool()> &stop = {});
        /// Summed cost of consecutive nodes of order.
        static double length(const Eigen::MatrixXd &cost, const std::vector<int> &order);
        /// Nearest-neighbour construction only.
        static std::vector<int> nearestNeighbour(const Eigen::MatrixXd &cost);
    };
}  // namespace hire

#endif
