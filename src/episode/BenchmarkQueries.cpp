#include "hire/episode/BenchmarkQueries.h"

#include <cmath>
#include <deque>
#include <random>

#include "hire/spaces/PositionYawStateSpace.h"

namespace hire::episode
{
    void QueryParams::validate() const
    {
        requireInRange(count, 1, 100000, "query count");
        requireInRange(minDistance, 0.0, 1e4, "query minimum distance (m)");
        requireInRange(gridStep, 0.05, 1.0, "reachability lattice step (m)");
        requireInRange(originSearchRadius, 0.0, 10.0, "origin search radius (m)");
        requireInRange(attemptsPerQuery, 1, 1e6, "attempts per query");
    }

    std::vector<Vec3> reachableFreePositions(const ompl::base::SpaceInformationPtr &si,
                                             const Vec3 &origin, const QueryParams &params)
    {
        params.validate();
        requireFinite(origin, "query origin");
        const auto *space = si->getStateSpace()->as<spaces::PositionYawStateSpace>();
        const Box3 bounds = space->bounds();
        const Vec3 lo = bounds.min(), hi = bounds.max();
        const double h = params.gridStep;
        // Lattice through origin: index i maps to origin + (i - o) * h.
        Eigen::Vector3i n, o;
        for (int a = 0; a < 3; ++a)
        {
            o[a] = int(std::floor((origin[a] - lo[a]) / h));
            n[a] = o[a] + int(std::floor((hi[a] - origin[a]) / h)) + 1;
        }
        auto at = [&](const Eigen::Vector3i &c)
        { return Vec3(origin + (c - o).cast<double>() * h); };
        auto inside = [&](const Eigen::Vector3i &c)
        { return (c.array() >= 0).all() && (c.array() < n.array()).all(); };
        auto flat = [&](const Eigen::Vector3i &c)
        { return (std::size_t(c.z()) * std::size_t(n.y()) + std::size_t(c.y())) * n.x() + c.x(); };
        ompl::base::State *state = si->allocState();
        auto valid = [&](const Eigen::Vector3i &c)
        {
            spaces::PositionYawStateSpace::set(state, at(c), 0.0);
            return si->isValid(state);
        };

        // The nearest valid lattice state to origin within the search radius.
        const int r = int(std::ceil(params.originSearchRadius / h));
        Eigen::Vector3i seed(-1, -1, -1);
        double best = INFINITY;
        for (int dz = -r; dz <= r; ++dz)
            for (int dy = -r; dy <= r; ++dy)
                for (int dx = -r; dx <= r; ++dx)
                {
                    const Eigen::Vector3i c = o + Eigen::Vector3i(dx, dy, dz);
                    const double d = (at(c) - origin).norm();
                    if (d <= params.originSearchRadius + 1e-9 && d < best && inside(c) && valid(c))
                    {
                        best = d;
                        seed = c;
                    }
                }
        if (!std::isfinite(best))
        {
            si->freeState(state);
            throw InvalidInput("no free state within " + std::to_string(params.originSearchRadius) +
                               " m of the query origin (is the map explored there?)");
        }
        std::vector<char> seen(std::size_t(n.prod()), 0);
        std::deque<Eigen::Vector3i> open{seed};
        seen[flat(seed)] = 1;
        std::vector<Vec3> out;
        const Eigen::Vector3i steps[6] = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                          {0, -1, 0}, {0, 0, 1},  {0, 0, -1}};
        while (!open.empty())
        {
            const Eigen::Vector3i c = open.front();
            open.pop_front();
            out.push_back(at(c));
            for (const auto &s : steps)
            {
                const Eigen::Vector3i m = c + s;
                if (!inside(m) || seen[flat(m)])
                    continue;
                seen[flat(m)] = 1;
                if (valid(m))
                    open.push_back(m);
            }
        }
        si->freeState(state);
        return out;
    }

    std::vector<PointQuery> makePointQueries(const std::vector<Vec3> &reachable,
                                             const QueryParams &params)
    {
        params.validate();
        if (reachable.size() < 2)
            throw InvalidInput("fewer than two reachable free positions for queries");
        std::mt19937_64 rng(params.seed);
        std::uniform_int_distribution<std::size_t> pick(0, reachable.size() - 1);
        std::uniform_real_distribution<double> yaw(-M_PI, M_PI);
        std::vector<PointQuery> out;
        for (int q = 0; q < params.count; ++q)
        {
            bool found = false;
            for (int a = 0; a < params.attemptsPerQuery && !found; ++a)
            {
                const Vec3 &s = reachable[pick(rng)], &g = reachable[pick(rng)];
                if ((s - g).norm() < std::max(params.minDistance, 1e-9))
                    continue;
                const double ys = yaw(rng), yg = yaw(rng);
                out.push_back({s, g, ys, yg});
                found = true;
            }
            if (!found)
                throw InvalidInput("no start/goal pair " + std::to_string(params.minDistance) +
                                   " m apart after " + std::to_string(params.attemptsPerQuery) +
                                   " draws (free component too small?)");
        }
        return out;
    }
}  // namespace hire::episode
