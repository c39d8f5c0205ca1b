#include "hire/planners/hire/PathSelector.h"

#include <algorithm>
#include <cmath>
#include <queue>

#include "hire/core/OpenTour.h"
#include "hire/planners/hire/InformationGainRateObjective.h"

namespace hire::planners
{
    const ParamTable<PathSelectionParams> &PathSelectionParams::table()
    {
        using P = PathSelectionParams;
        using R = ParamRange;
        static const ParamTable<P> t =
            ParamTable<P>()
                .real("alpha", &P::alpha, R::closed(0, 1), "PathSelectionParams::alpha",
                      "candidates while IG >= alpha * IG_max")
                .integer("max_candidates", &P::maxCandidates, R::closed(1, 1000),
                         "PathSelectionParams::maxCandidates", "candidates scored (Alg. 2)")
                .integer("near_candidates", &P::nearCandidates, R::closed(0, 1000),
                         "PathSelectionParams::nearCandidates",
                         "goals nearest by roadmap distance also scored; 0 = Alg. 2 (ours)")
                .real("min_information_gain", &P::minInformationGain, R::closed(0, 1e6),
                      "PathSelectionParams::minInformationGain",
                      "IG (voxels) below which a node is no candidate")
                .real("max_velocity", &P::maxVelocity, R::closed(0.01, 20),
                      "PathSelectionParams::maxVelocity", "linear speed of t_est (m/s)")
                .real("max_yaw_rate", &P::maxYawRate, R::closed(0.01, 20),
                      "PathSelectionParams::maxYawRate", "yaw rate of t_est (rad/s)")
                .real("min_path_time", &P::minPathTime, R::closed(1e-3, 10),
                      "PathSelectionParams::minPathTime", "lower bound of t_est (s)")
                .integer("max_gain_refresh", &P::maxGainRefresh, R::closed(0, 10000),
                         "PathSelectionParams::maxGainRefresh",
                         "stale candidates re-evaluated per selection")
                .integer("max_goal_visits", &P::maxGoalVisits, R::closed(1, 1000),
                         "PathSelectionParams::maxGoalVisits",
                         "nodes reached this often as goals are retired")
                .real("waypoint_gain_weight", &P::waypointGainWeight, R::closed(0, 1),
                      "PathSelectionParams::waypointGainWeight",
                      "weight of the waypoints' gains before the goal in S; 1 = eq. 3 (ours)")
                .flag("tour_order", &P::tourOrder, "PathSelectionParams::tourOrder",
                      "goals in the order of a tour over goal regions (ours; false: Alg. 2)")
                .real("tour_region_radius", &P::tourRegionRadius, R::closed(0.1, 50),
                      "PathSelectionParams::tourRegionRadius",
                      "radius of a goal region of that tour (m)")
                .integer("tour_max_regions", &P::tourMaxRegions, R::closed(2, 500),
                         "PathSelectionParams::tourMaxRegions", "regions in that tour at most")
                .real("tour_min_share", &P::tourMinShare, R::closed(0, 1),
                      "PathSelectionParams::tourMinShare",
                      "a region enters the tour when its seed's IG is this share of IG_max")
                .real("tour_local_radius", &P::tourLocalRadius, R::closed(0, 50),
                      "PathSelectionParams::tourLocalRadius",
                      "goals this close along the roadmap come before the tour (m; 0: off)");
        return t;
    }

    namespace
    {
        /// 2-opt sweeps of the region tour: tens of regions settle in a few.
        constexpr int kTourTwoOptPasses = 50;
    }  // namespace

    double PathSelector::score(const Roadmap &roadmap, const std::vector<std::size_t> &path,
                               double startYaw, const GainAt &gainAt,
                               std::vector<double> &yaws) const
    {
        // Eq. 3 (waypoints before the goal weighted by waypointGainWeight); t from
        // InformationGainRateObjective::segmentTime per segment, starting from the robot's current
        // yaw.
        yaws.resize(path.size());
        double gain = 0.0;
        double time = 0.0;
        double yaw = startYaw;
        for (std::size_t i = 0; i < path.size(); ++i)
        {
            const RoadmapNode &n = roadmap.node(path[i]);
            double heading = n.bestYaw;
            double length = 0.0;
            if (i + 1 < path.size())
            {
                const Vec3 d = roadmap.node(path[i + 1]).position - n.position;
                heading = std::atan2(d.y(), d.x());
                length = d.norm();
            }
            yaws[i] = heading;
            gain +=
                (i + 1 < path.size() ? params_.waypointGainWeight : 1.0) * gainAt(path[i], heading);
            const double turn = std::abs(std::remainder(heading - yaw, 2.0 * M_PI));
            time += InformationGainRateObjective::segmentTime(length, turn, params_.maxVelocity,
                                                              params_.maxYawRate);
            yaw = heading;
        }
        return gain / std::max(time, params_.minPathTime);
    }

    void PathSelector::keepIfBetter(const Roadmap &roadmap, std::size_t start, std::size_t goal,
                                    const std::vector<std::size_t> &predecessor, double startYaw,
                                    const GainAt &gainAt, std::optional<SelectedPath> &best) const
    {
        const std::vector<std::size_t> path = Roadmap::extractPath(start, goal, predecessor);
        if (path.empty())
            return;
        std::vector<double> yaws;
        const double s = score(roadmap, path, startYaw, gainAt, yaws);
        if (!best || s > best->score)
            best = SelectedPath{path, std::move(yaws), s};
    }

    bool PathSelector::isGoalCandidate(const Roadmap &roadmap, std::size_t i,
                                       const std::vector<unsigned> &goalVisits) const
    {
        const RoadmapNode &n = roadmap.node(i);
        return n.alive &&
               (i >= goalVisits.size() || goalVisits[i] < unsigned(params_.maxGoalVisits)) &&
               n.bestGain >= params_.minInformationGain;
    }

    std::optional<SelectedPath> PathSelector::select(
        const Roadmap &roadmap, std::size_t start, double startYaw,
        const std::unordered_set<std::size_t> &excluded, const std::vector<unsigned> &goalVisits,
        const GainAt &gainAt, const RefreshFunction &refresh)
    {
        std::vector<double> distance;
        std::vector<std::size_t> predecessor;
        roadmap.shortestPaths(start, distance, predecessor, &excluded);
        auto eligible = [&](std::size_t i)
        {
            return std::isfinite(distance[i]) && !excluded.count(i) &&
                   isGoalCandidate(roadmap, i, goalVisits);
        };
        using Entry = std::pair<double, std::size_t>;
        std::priority_queue<Entry> pq;  // PQ_ig
        for (std::size_t i = 0; i < roadmap.nodeCount(); ++i)
            if (eligible(i))
                pq.emplace(roadmap.node(i).bestGain, i);

        double gainMax = -1.0;
        int refreshed = 0;
        candidates_ = 0;
        std::optional<SelectedPath> best;
        std::unordered_set<std::size_t> scored;
        auto consider = [&](std::size_t i)
        {
            ++candidates_;
            scored.insert(i);
            keepIfBetter(roadmap, start, i, predecessor, startYaw, gainAt, best);
        };
        // Lazy refresh (ours, beyond the paper's selective update): a stale gain is re-evaluated
        // before it is scored, so chosen goals carry current gains. True when it re-evaluated.
        auto refreshStale = [&](std::size_t i)
        {
            if (refreshed < params_.maxGainRefresh && refresh && refresh(i))
            {
                ++refreshed;
                return true;
            }
            return false;
        };
        while (!pq.empty() && candidates_ < params_.maxCandidates)
        {
            const auto [g, i] = pq.top();
            pq.pop();
            if (refreshStale(i))
            {
                if (eligible(i))
                    pq.emplace(roadmap.node(i).bestGain, i);  // re-queued at its current gain
                continue;
            }
            if (gainMax < 0.0)
                gainMax = g;
            if (g < params_.alpha * gainMax)
                break;
            consider(i);
        }
        if (params_.nearCandidates > 0)
            considerNearest(roadmap, distance, scored, eligible, refreshStale, consider);
        if (params_.tourOrder && gainMax >= 0.0)
            if (std::optional<SelectedPath> toured =
                    selectByTour(roadmap, start, startYaw, excluded, distance, predecessor,
                                 eligible, refreshStale, gainAt, gainMax))
                best = std::move(toured);
        bestGain_ = std::max(0.0, gainMax);
        return best;
    }

    void PathSelector::considerNearest(const Roadmap &roadmap, const std::vector<double> &distance,
                                       const std::unordered_set<std::size_t> &scored,
                                       const std::function<bool(std::size_t)> &eligible,
                                       const std::function<bool(std::size_t)> &refresh,
                                       const std::function<void(std::size_t)> &consider) const
    {
        std::vector<std::size_t> near;
        for (std::size_t i = 0; i < roadmap.nodeCount(); ++i)
            if (eligible(i) && !scored.count(i))
                near.push_back(i);
        std::sort(near.begin(), near.end(),
                  [&](std::size_t a, std::size_t b)
                  { return distance[a] < distance[b] || (distance[a] == distance[b] && a < b); });
        int taken = 0;
        for (std::size_t k = 0; k < near.size() && taken < params_.nearCandidates; ++k)
        {
            const std::size_t i = near[k];
            if (refresh(i) && !eligible(i))
                continue;
            ++taken;
            consider(i);
        }
    }

    std::optional<SelectedPath> PathSelector::selectByTour(
        const Roadmap &roadmap, std::size_t start, double startYaw,
        const std::unordered_set<std::size_t> &excluded, const std::vector<double> &distance,
        const std::vector<std::size_t> &predecessor,
        const std::function<bool(std::size_t)> &eligible,
        const std::function<bool(std::size_t)> &refresh, const GainAt &gainAt, double gainMax)
    {
        std::vector<std::size_t> ranked;
        for (std::size_t i = 0; i < roadmap.nodeCount(); ++i)
            if (eligible(i))
                ranked.push_back(i);
        auto higher = [&](std::size_t a, std::size_t b)
        {
            const double ga = roadmap.node(a).bestGain, gb = roadmap.node(b).bestGain;
            return ga > gb || (ga == gb && a < b);
        };
        std::sort(ranked.begin(), ranked.end(), higher);
        // Still a candidate once its gain is current (refreshed if stale, within the budget).
        auto current = [&](std::size_t i) { return !refresh(i) || eligible(i); };
        // Local goals first: the best-scoring one within tourLocalRadius of the start.
        if (params_.tourLocalRadius > 0.0)
        {
            std::optional<SelectedPath> local;
            for (std::size_t i : ranked)
                if (distance[i] <= params_.tourLocalRadius && current(i))
                    keepIfBetter(roadmap, start, i, predecessor, startYaw, gainAt, local);
            if (local)
                return local;
        }
        // Regions, highest gain first; a seed's gain is refreshed before it founds a region.
        std::vector<std::size_t> seeds;
        std::vector<std::vector<std::size_t>> members;
        for (std::size_t i : ranked)
        {
            const Vec3 &p = roadmap.node(i).position;
            auto near = std::find_if(
                seeds.begin(), seeds.end(),
                [&](std::size_t s)
                { return (roadmap.node(s).position - p).norm() <= params_.tourRegionRadius; });
            if (near != seeds.end())
                members[std::size_t(near - seeds.begin())].push_back(i);
            else if (int(seeds.size()) < params_.tourMaxRegions &&
                     roadmap.node(i).bestGain >= params_.tourMinShare * gainMax && current(i))
            {
                seeds.push_back(i);
                members.push_back({i});
            }
        }
        if (seeds.empty())
            return std::nullopt;

        // Open tour from the start over roadmap distances; pairs the excluded nodes cut apart
        // are joined through the start, where both are reachable.
        const int n = int(seeds.size()) + 1;
        Eigen::MatrixXd cost = Eigen::MatrixXd::Zero(n, n);
        std::vector<double> d;
        std::vector<std::size_t> pred;
        for (int a = 1; a < n; ++a)
        {
            const std::size_t sa = seeds[std::size_t(a - 1)];
            cost(0, a) = cost(a, 0) = distance[sa];
            if (a + 1 < n)
                roadmap.shortestPaths(sa, d, pred, &excluded);
            for (int b = a + 1; b < n; ++b)
            {
                const std::size_t sb = seeds[std::size_t(b - 1)];
                cost(a, b) = cost(b, a) =
                    std::isfinite(d[sb]) ? d[sb] : distance[sa] + distance[sb];
            }
        }
        const std::vector<int> order = OpenTour::solve(cost, kTourTwoOptPasses);

        std::optional<SelectedPath> best;
        for (std::size_t i : members[std::size_t(order[1] - 1)])
            if (current(i))
                keepIfBetter(roadmap, start, i, predecessor, startYaw, gainAt, best);
        return best;
    }
}  // namespace hire::planners
