// Open tours over a cost matrix: nearest neighbour + 2-opt (OpenTour.h).

#include "hire/core/OpenTour.h"

#include <algorithm>
#include <cmath>

#include "hire/core/Types.h"

namespace hire
{
    double OpenTour::length(const Eigen::MatrixXd &cost, const std::vector<int> &order)
    {
        double sum = 0.0;
        for (std::size_t k = 1; k < order.size(); ++k)
            sum += cost(order[k - 1], order[k]);
        return sum;
    }

    std::vector<int> OpenTour::nearestNeighbour(const Eigen::MatrixXd &cost)
    {
        const int n = int(cost.rows());
        std::vector<int> order{0};
        std::vector<bool> used(std::size_t(n), false);
        used[0] = true;
        for (int k = 1; k < n; ++k)
        {
            const int last = order.back();
            int next = -1;
            for (int j = 0; j < n; ++j)
                if (!used[std::size_t(j)] && (next < 0 || cost(last, j) < cost(last, next)))
                    next = j;
            used[std::size_t(next)] = true;
            order.push_back(next);
        }
        return order;
    }

    std::vector<int> OpenTour::solve(const Eigen::MatrixXd &cost, int maxPasses,
                                     const std::function<bool()> &stop)
    {
        if (cost.rows() != cost.cols() || cost.rows() == 0)
            throw InvalidInput("tour cost matrix must be square and non-empty");
        if (!cost.allFinite() || (cost.array() < 0).any() || !cost.isApprox(cost.transpose(), 1e-9))
            throw InvalidInput("tour cost matrix must be finite, non-negative and symmetric");
        requireInRange(maxPasses, 0, 1e6, "tour max_two_opt_passes");
        const auto stopped = [&]() { return stop && stop(); };
        std::vector<int> order = nearestNeighbour(cost);
        const int n = int(order.size());
        // Improvements smaller than this fraction of the tour are noise (rounding), not progress.
        const double eps = 1e-9 * (1.0 + length(cost, order));
        for (int pass = 0; pass < maxPasses; ++pass)
        {
            bool improved = false;
            // Reverse order[i..j]; node 0 stays first and the path's end is open.
            for (int i = 1; i + 1 < n && !stopped(); ++i)
                for (int j = i + 1; j < n; ++j)
                {
                    const int a = order[i - 1], b = order[i], c = order[j];
                    double before = cost(a, b), after = cost(a, c);
                    if (j + 1 < n)
                    {
                        const int d = order[j + 1];
                        before += cost(c, d);
                        after += cost(b, d);
                    }
                    if (after < before - eps)
                    {
                        std::reverse(order.begin() + i, order.begin() + j + 1);
                        improved = true;
                    }
                }
            if (!improved || stopped())
                break;
        }
        return order;
    }
}  // namespace hire
