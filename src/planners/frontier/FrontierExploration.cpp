#include "hire/planners/frontier/FrontierExploration.h"
#include "hire/core/Stopwatch.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <tuple>

namespace hire::planners
{
    const ParamTable<FrontierExplorationParams> &FrontierExplorationParams::table()
    {
        static const ParamTable<FrontierExplorationParams> t =
            ParamTable<FrontierExplorationParams>().real(
                "view_radius", &FrontierExplorationParams::viewRadius, ParamRange::closed(0.1, 10),
                "FrontierExplorationParams::viewRadius",
                "a cluster's view is searched among the reachable cells this close to it (m)");
        return t;
    }

    void FrontierExplorationParams::validate() const
    {
        table().check(*this);
    }

    FrontierExploration::FrontierExploration(const ompl::base::SpaceInformationPtr &si,
                                             std::shared_ptr<const OccupancyMap> map)
        : FrontierPlannerBase(si, std::move(map), "Frontier")
    {
        declareParams(Planner::params(), FrontierExplorationParams::table(), &params_);
    }

    void FrontierExploration::setup()
    {
        FrontierPlannerBase::setup();
        params_.validate();
    }

    FreeSpaceGrid::Cell FrontierExploration::clusterView(std::size_t i) const
    {
        const double tanV = std::tan(0.5 * gainParams_.vfovDeg * M_PI / 180.0);
        const Vec3 &c = clusters_[i].centroid;
        const double res = map_->resolution();
        using Key = std::tuple<long, double, FreeSpaceGrid::Cell>;
        std::optional<Key> bestInView, bestAny;
        const auto search = [&](double radius)
        {
            for (FreeSpaceGrid::Cell cell : grid_->cellsWithin(c, radius))
            {
                if (!std::isfinite(search_.distance(cell)))
                    continue;
                const Vec3 d = c - grid_->center(cell);
                const double deficit = clearanceParams_.clearance - grid_->clearance(cell);
                const Key key{std::lround(deficit / res), d.norm(), cell};
                const double horizontal = d.head<2>().norm();
                const bool inView = horizontal >= grid_->spacing() &&
                                    std::abs(d.z()) <= horizontal * tanV &&
                                    d.norm() <= gainParams_.range;
                if (!bestAny || key < *bestAny)
                    bestAny = key;
                if (inView && (!bestInView || key < *bestInView))
                    bestInView = key;
            }
        };
        search(params_.viewRadius);
        // A centroid outside the valid cells' heights (a cluster on the floor under the
        // planner's floor raised over the people) is in the camera's view only from farther
        // out: the search then widens by the horizontal distance at which the vertical field
        // of view reaches it from the nearest valid height (from 2.1 m, about 3.7 m for the
        // floor; no cell within 1.5 m of a floor cluster is valid there, and such clusters had
        // no view: completion at coverage 0.983 on floorplan2_dynamic_5).
        const auto [zLow, zHigh] = grid_->heightLimits();
        const double below = std::max({0.0, zLow - c.z(), c.z() - zHigh});
        if (!bestInView && below > 0.0)
        {
            const std::optional<Key> nearAny = bestAny;
            search(params_.viewRadius + below / tanV);
            if (!bestInView)
                bestAny = nearAny;  // no view from farther either: as before
        }
        if (bestInView || bestAny)
            return std::get<2>(bestInView ? *bestInView : *bestAny);
        return FreeSpaceGrid::kNone;
    }

    std::optional<FrontierTarget> FrontierExploration::chooseTarget(
        const ompl::base::PlannerTerminationCondition &ptc)
    {
        auto t0 = SteadyClock::now();
        views_.assign(clusters_.size(), FreeSpaceGrid::kNone);
        for (std::size_t i = 0; i < clusters_.size(); ++i)
        {
            if (ptc)
                return std::nullopt;
            views_[i] = clusterView(i);
        }
        times_.pruneGainMs += millisecondsSince(t0);

        // The nearest cluster by path length (Yamauchi: "the nearest accessible frontier").
        t0 = SteadyClock::now();
        std::optional<FrontierTarget> best;
        double bestDistance = kInfinity;
        for (std::size_t i = 0; i < clusters_.size(); ++i)
        {
            if (views_[i] == FreeSpaceGrid::kNone)
                continue;
            const double d = search_.distance(views_[i]);
            if (d < bestDistance)
            {
                bestDistance = d;
                best = FrontierTarget{i, views_[i], 0.0};
            }
        }
        if (best)
        {
            const Vec3 view = grid_->center(best->cell);
            best->yaw = facingYaw(clusters_[best->cluster], view, 0.0);
        }
        times_.pathMs += millisecondsSince(t0);
        return best;
    }
}  // namespace hire::planners
