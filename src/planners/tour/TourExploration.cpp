#include "hire/planners/tour/TourExploration.h"
#include "hire/core/Stopwatch.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "hire/core/Fnv1a.h"
#include "hire/planners/tour/TourSolver.h"

namespace hire::planners
{
    const ParamTable<TourParams> &TourParams::table()
    {
        static const ParamTable<TourParams> t = ParamTable<TourParams>().integer(
            "max_two_opt_passes", &TourParams::maxTwoOptPasses, ParamRange::closed(0, 1e6),
            "TourParams::maxTwoOptPasses", "2-opt sweeps over the tour per iteration");
        return t;
    }

    void TourParams::validate() const
    {
        table().check(*this);
    }

    TourExploration::TourExploration(const ompl::base::SpaceInformationPtr &si,
                                     std::shared_ptr<const OccupancyMap> map)
        : FrontierPlannerBase(si, std::move(map), "Tour")
    {
        declareParams(Planner::params(), TourParams::table(), &params_);
        declareParams(Planner::params(), ViewpointParams::plannerTable(), &viewParams_);
    }

    void TourExploration::setup()
    {
        FrontierPlannerBase::setup();
        params_.validate();
        // The view model is the camera of the information gain (paper Table I).
        viewParams_.hfovDeg = gainParams_.hfovDeg;
        viewParams_.vfovDeg = gainParams_.vfovDeg;
        viewParams_.range = gainParams_.range;
        sampler_ = std::make_unique<ViewpointSampler>(viewParams_);
    }

    std::uint64_t TourExploration::clusterKey(const FrontierCluster &c)
    {
        // A word per (grid-ordered) voxel index.
        Fnv1a h;
        h.mix(c.voxels.size());
        for (const Eigen::Vector3i &v : c.voxels)
            h.mix((std::uint64_t(std::uint32_t(v.x())) << 42) ^
                  (std::uint64_t(std::uint32_t(v.y())) << 21) ^
                  std::uint64_t(std::uint32_t(v.z())));
        return h.value();
    }

    void TourExploration::clear()
    {
        FrontierPlannerBase::clear();
        costCache_.clear();
        viewCache_.clear();
        tour_.clear();
        tourLength_ = 0.0;
    }

    Eigen::MatrixXd TourExploration::distanceMatrix(
        const std::vector<std::size_t> &idx, const ompl::base::PlannerTerminationCondition &ptc)
    {
        const int n = int(idx.size()) + 1;
        std::vector<FreeSpaceGrid::Cell> cell{search_.source()};
        for (std::size_t i : idx)
            cell.push_back(views_[i]);
        auto key = [](FreeSpaceGrid::Cell a, FreeSpaceGrid::Cell b)
        { return (std::uint64_t(std::min(a, b)) << 32) | std::max(a, b); };
        // Costs between view points kept from earlier iterations are reused, as FUEL keeps the
        // costs between unchanged frontier clusters; the robot's row is always fresh. Then
        // straight-line lower bounds, replaced by lattice path costs while time lasts.
        Eigen::MatrixXd cost = Eigen::MatrixXd::Zero(n, n);
        std::vector<bool> known(std::size_t(n * n), false);
        std::unordered_map<std::uint64_t, double> cache;
        for (int a = 0; a < n; ++a)
            for (int b = a + 1; b < n; ++b)
            {
                double d = (grid_->center(cell[a]) - grid_->center(cell[b])).norm();
                if (a == 0)
                {
                    d = search_.distance(cell[b]);
                    known[std::size_t(b)] = known[std::size_t(b * n)] = true;
                }
                else if (auto it = costCache_.find(key(cell[a], cell[b])); it != costCache_.end())
                {
                    d = it->second;
                    cache.emplace(it->first, d);
                    known[std::size_t(a * n + b)] = known[std::size_t(b * n + a)] = true;
                }
                cost(a, b) = cost(b, a) = d;
            }
        // Searches from the view points with most missing pairs first: one search from a new view
        // point fills its whole row, so a single new cluster costs a single search.
        auto isKnown = [&](int a, int b) { return known[std::size_t(a * n + b)]; };
        GridSearch search;
        while (!ptc)
        {
            int source = -1, most = 0;
            for (int a = 1; a < n; ++a)
            {
                int missing = 0;
                for (int b = 1; b < n; ++b)
                    missing += b != a && !isKnown(a, b);
                if (missing > most)
                {
                    most = missing;
                    source = a;
                }
            }
            if (source < 0)
                break;
            std::vector<FreeSpaceGrid::Cell> targets;
            for (int b = 1; b < n; ++b)
                if (b != source && !isKnown(source, b))
                    targets.push_back(cell[b]);
            if (!search.run(*grid_, cell[source], ptc, targets))
                break;
            ++matrixSearches_;
            for (int b = 1; b < n; ++b)
            {
                if (b == source || isKnown(source, b))
                    continue;
                // Unreachable pairs (none when both are reachable from the robot) keep the
                // straight-line bound.
                const double d = search.distance(cell[b]);
                if (std::isfinite(d))
                {
                    cost(source, b) = cost(b, source) = d;
                    cache.emplace(key(cell[source], cell[b]), d);
                }
                known[std::size_t(source * n + b)] = known[std::size_t(b * n + source)] = true;
            }
        }
        costCache_ = std::move(cache);  // only pairs of current view points survive
        return cost;
    }

    std::optional<FrontierTarget> TourExploration::chooseTarget(
        const ompl::base::PlannerTerminationCondition &ptc)
    {
        tour_.clear();
        tourLength_ = 0.0;
        matrixSearches_ = 0;

        auto t0 = SteadyClock::now();
        views_.assign(clusters_.size(), FreeSpaceGrid::kNone);
        viewYaws_.assign(clusters_.size(), 0.0);
        std::vector<std::size_t> idx;
        // FUEL keeps the view points of clusters the map update left unchanged: a cluster with
        // exactly the voxels of one of the last iteration keeps its view while that view is still
        // valid and reachable.
        std::unordered_map<std::uint64_t, Viewpoint> cache;
        for (std::size_t i = 0; i < clusters_.size(); ++i)
        {
            if (ptc)
                break;
            const std::uint64_t id = clusterKey(clusters_[i]);
            std::optional<Viewpoint> v;
            if (auto it = viewCache_.find(id);
                it != viewCache_.end() && std::isfinite(search_.distance(it->second.cell)))
                v = it->second;
            else
                v = sampler_->best(*map_, *grid_, search_, clusters_[i]);
            if (!v)
                continue;
            cache.emplace(id, *v);
            views_[i] = v->cell;
            viewYaws_[i] = v->yaw;
            idx.push_back(i);
        }
        viewCache_ = std::move(cache);
        times_.pruneGainMs += millisecondsSince(t0);
        if (idx.empty())
            return std::nullopt;

        t0 = SteadyClock::now();
        const Eigen::MatrixXd cost = distanceMatrix(idx, ptc);
        times_.roadmapMs += millisecondsSince(t0);

        t0 = SteadyClock::now();
        const std::vector<int> order = TourSolver::solve(cost, params_.maxTwoOptPasses, ptc);
        tourLength_ = TourSolver::length(cost, order);
        for (std::size_t k = 1; k < order.size(); ++k)
            tour_.push_back(idx[std::size_t(order[k] - 1)]);
        times_.pathMs += millisecondsSince(t0);
        const std::size_t first = tour_.front();
        return FrontierTarget{first, views_[first], viewYaws_[first]};
    }
}  // namespace hire::planners
