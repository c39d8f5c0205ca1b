// Completion that is true (ExplorerParams::completionCheck): before a mission ends on the
// planner's verdict, the map's known free space is searched for a view the planner still finds
// informative. A roadmap or a frontier list can miss what the map holds (a start component with
// no goal, a gap the sampler never hit); the lattice search does not depend on either.
#include <ompl/base/PlannerTerminationCondition.h>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_set>

#include "hire/exploration/Explorer.h"
#include "hire/planners/frontier/FreeSpaceGrid.h"
#include "hire/validity/OctomapValidity.h"

namespace hire::exploration
{
    namespace
    {
        using Cell = planners::FreeSpaceGrid::Cell;
        constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

        /// Block of lattice coordinates ijk, blocks of side `side` cells, as one key.
        std::uint64_t blockKey(const Eigen::Vector3i &ijk, int side)
        {
            const auto b = [&](int k) { return std::uint64_t(ijk[k] / side); };
            return (b(0) << 42) | (b(1) << 21) | b(2);
        }

        /// The first cell of each block of side `side` among cells[from..] (in their order)
        /// appended to out; false, with out as it was, once that exceeds `limit` cells.
        bool appendFirstPerBlock(const planners::FreeSpaceGrid &grid,
                                 const std::vector<std::pair<double, Cell>> &cells,
                                 std::size_t from, int side, std::size_t limit,
                                 std::vector<Cell> &out)
        {
            const std::size_t size = out.size();
            std::unordered_set<std::uint64_t> blocks;
            for (std::size_t k = from; k < cells.size(); ++k)
                if (blocks.insert(blockKey(grid.coords(cells[k].second), side)).second)
                {
                    if (blocks.size() > limit)
                    {
                        out.resize(size);
                        return false;
                    }
                    out.push_back(cells[k].second);
                }
            return true;
        }

        /// The views the check evaluates (ExplorerParams::completionCheckViews), nearest (by
        /// path cost) first: of the reachable cells on every other lattice index, the nearest
        /// half of `views`, then, beyond them, the nearest cell of each block of those cells,
        /// the blocks' side the least that leaves at most the other half.
        std::vector<Cell> candidateCells(const planners::FreeSpaceGrid &grid,
                                         const planners::GridSearch &search, std::size_t views)
        {
            std::vector<std::pair<double, Cell>> cells;
            for (Cell c = 0; c < grid.cellCount(); ++c)
            {
                const double d = search.distance(c);
                const Eigen::Vector3i ijk = grid.coords(c);
                if (std::isfinite(d) && ijk.x() % 2 == 0 && ijk.y() % 2 == 0 && ijk.z() % 2 == 0)
                    cells.emplace_back(d, c);
            }
            std::sort(cells.begin(), cells.end());
            const std::size_t nearCount = std::min(cells.size(), views / 2);
            std::vector<Cell> out;
            out.reserve(views);
            for (std::size_t k = 0; k < nearCount; ++k)
                out.push_back(cells[k].second);
            // Blocks of side 2 f lattice cells hold up to f^3 of the candidates.
            for (int side = 2;
                 !appendFirstPerBlock(grid, cells, nearCount, side, views - nearCount, out);
                 side += 2)
            {
            }
            return out;
        }

        /// The cell of way at least `distance` (m, along it) before `closed`, or its first:
        /// the camera sees the voxels ahead of the box, not those beside it.
        std::vector<Cell>::const_iterator gateBefore(const planners::FreeSpaceGrid &grid,
                                                     const std::vector<Cell> &way,
                                                     std::vector<Cell>::const_iterator closed,
                                                     double distance)
        {
            auto gate = closed - 1;
            for (double back = 0.0; gate != way.begin() && back < distance; --gate)
                back += (grid.center(*gate) - grid.center(*(gate - 1))).norm();
            return gate;
        }

        /// Yaws for a flight through pts: along each segment (yaw while hovering in place), and
        /// arrivalYaw at the end, the view's best, unless it is NaN (no preferred heading). A
        /// view the check flies to is judged by what the camera sees there: arriving along the
        /// last segment, it looked at the stairwell's wall, not over the slab.
        std::vector<double> travelYaws(const std::vector<Vec3> &pts, double yaw, double arrivalYaw)
        {
            std::vector<double> yaws;
            for (std::size_t k = 0; k + 1 < pts.size(); ++k)
            {
                const Vec3 d = pts[k + 1] - pts[k];
                yaws.push_back(d.head<2>().norm() > 1e-6 ? std::atan2(d.y(), d.x())
                                                         : (yaws.empty() ? yaw : yaws.back()));
            }
            yaws.push_back(std::isfinite(arrivalYaw) ? arrivalYaw
                                                     : (yaws.empty() ? yaw : yaws.back()));
            return yaws;
        }
    }  // namespace

    bool Explorer::hiddenByRetiredView(const Vec3 &view, double predictedGain, Hiding rule) const
    {
        return std::any_of(retiredViews_.begin(), retiredViews_.end(),
                           [&](const RetiredView &r)
                           {
                               const double bar =
                                   rule == Hiding::ByPrediction ? r.predictedGain : r.gained;
                               return (r.position - view).norm() <= params_.stallRadius &&
                                      predictedGain <= params_.completionCheckGainRatio * bar;
                           });
    }

    void Explorer::noteCheckOutcome(bool unproductive)
    {
        if (!unproductive)
        {
            resetCheckTries();
            return;
        }
        ++unproductiveChecks_;
        spentCheckGain_ = std::max(spentCheckGain_, goalGain_);
    }

    void Explorer::resetCheckTries()
    {
        unproductiveChecks_ = 0;
        spentCheckGain_ = 0.0;
    }

    bool Explorer::startCheckFlight(double t, const std::vector<Vec3> &pts, double yaw,
                                    const Vec3 &velocity, double gainVolume, double arrivalYaw,
                                    IterationRecord &rec)
    {
        const Vec3 &goal = pts.back();
        const std::vector<double> yaws = travelYaws(
            pts, yaw, std::isfinite(arrivalYaw) ? arrivalYaw : exploration_->viewYaw(goal));
        const TrajectoryKind kind = startTrajectory(t, pts, yaws, yaw, velocity, rec);
        if (kind == TrajectoryKind::Failed)
            return false;
        beginGoalFlight(t, pts, gainVolume, kind, rec);
        return true;
    }

    bool Explorer::flyToRemainingView(double t, const Vec3 &position, const Vec3 &velocity,
                                      double yaw, IterationRecord &rec)
    {
        const int stride = std::clamp(
            int(std::lround(params_.completionCheckSpacing / map_->resolution())), 1, 16);
        const planners::FreeSpaceGrid grid(si_, *map_, stride);
        const Cell source = grid.nearestEntry(position, 1.0);
        if (source == planners::FreeSpaceGrid::kNone)
            return false;
        const auto ptc =
            ompl::base::timedPlannerTerminationCondition(params_.completionCheckTimeBudget);
        planners::GridSearch search;
        search.run(grid, source, ptc);
        const double minGain = exploration_->minInformationGain();
        // Past the tries, only views that predict far more than the spent ones did.
        const bool pastTries = unproductiveChecks_ >= params_.completionCheckTries;
        const double spentBar = params_.completionCheckGainRatio * spentCheckGain_;  // m^3
        int attempts = 0;
        const auto fly = [&](Cell c, double gainVolume)
        {
            ++attempts;
            return flyAlong(grid, search.path(c), position, yaw, velocity, gainVolume, kNaN,
                            GoalSource::CompletionCheck, t, rec);
        };
        // Views a retired one hides by its prediction but not by its outcome, nearest first:
        // flown to only when no other view is left.
        std::vector<std::pair<Cell, double>> fallback;
        for (const Cell c : candidateCells(grid, search, std::size_t(params_.completionCheckViews)))
        {
            if (ptc || attempts > params_.maxReselections)
                break;  // the fallback's loop stops at once as well
            const Vec3 goal = grid.center(c);
            const double gain = exploration_->viewGain(goal);
            const double gainVolume = gain * map_->voxelVolume();  // m^3
            if (gain < minGain || (pastTries && gainVolume <= spentBar))
                continue;
            if (!hiddenByRetiredView(goal, gainVolume, Hiding::ByPrediction))
            {
                if (fly(c, gainVolume))
                    return true;
            }
            else if (!hiddenByRetiredView(goal, gainVolume, Hiding::ByOutcome))
                fallback.emplace_back(c, gainVolume);
        }
        for (const auto &[c, gainVolume] : fallback)
        {
            if (ptc || attempts > params_.maxReselections)
                break;
            if (fly(c, gainVolume))
                return true;
        }
        rec.plannerBudgetHit = rec.plannerBudgetHit || bool(ptc);
        if (ptc || pastTries || attempts > params_.maxReselections ||
            params_.completionCheckGateDistance <= 0.0 || !checker_)
            return false;
        return flyToGate(t, position, velocity, yaw, grid, search, source, rec);
    }

    bool Explorer::flyToGate(double t, const Vec3 &position, const Vec3 &velocity, double yaw,
                             const planners::FreeSpaceGrid &grid, const planners::GridSearch &known,
                             Cell source, IterationRecord &rec)
    {
        // The same lattice with unknown voxels passable: its cells and indices are the known
        // grid's.
        auto si = std::make_shared<ompl::base::SpaceInformation>(si_->getStateSpace());
        validity::installOctomapValidity(si, map_, checker_->box(), UnknownPolicy::Free);
        si->setup();
        const planners::FreeSpaceGrid open(si, *map_, grid.stride());
        const auto ptc =
            ompl::base::timedPlannerTerminationCondition(params_.completionCheckTimeBudget);
        planners::GridSearch search;
        search.run(open, source, ptc);
        const double minGain = exploration_->minInformationGain();
        for (const Cell c : candidateCells(open, search, std::size_t(params_.completionCheckViews)))
        {
            if (ptc)
                break;
            // An informative view the robot could stand at once the way is seen.
            if (std::isfinite(known.distance(c)) || !grid.valid(c))
                continue;
            const Vec3 view = grid.center(c);
            const double gain = exploration_->viewGain(view);
            const double gainVolume = gain * map_->voxelVolume();
            if (gain < minGain || hiddenByRetiredView(view, gainVolume, Hiding::ByPrediction))
                continue;
            const std::vector<Cell> way = search.path(c);
            const auto closed = std::find_if(
                way.begin(), way.end(), [&](Cell k) { return !std::isfinite(known.distance(k)); });
            if (closed == way.begin() || closed == way.end())
                continue;
            const auto gate = gateBefore(grid, way, closed, params_.completionCheckGateDistance);
            const Vec3 at = grid.center(*gate);
            if (std::any_of(gatesFlown_.begin(), gatesFlown_.end(),
                            [&](const Vec3 &g) { return (g - at).norm() <= params_.stallRadius; }))
                continue;
            const Vec3 ahead = grid.center(*closed) - at;
            const double lookYaw = std::atan2(ahead.y(), ahead.x());
            const double gateGain = exploration_->viewGain(at) * map_->voxelVolume();
            gatesFlown_.push_back(at);
            if (flyAlong(grid, known.path(*gate), position, yaw, velocity, gateGain, lookYaw,
                         GoalSource::CompletionGate, t, rec))
                return true;
        }
        rec.plannerBudgetHit = rec.plannerBudgetHit || bool(ptc);
        return false;
    }

    bool Explorer::flyAlong(const planners::FreeSpaceGrid &grid, const std::vector<Cell> &cells,
                            const Vec3 &position, double yaw, const Vec3 &velocity,
                            double gainVolume, double arrivalYaw, GoalSource source, double t,
                            IterationRecord &rec)
    {
        std::vector<Vec3> centres;
        for (const Cell k : cells)
            centres.push_back(grid.center(k));
        std::vector<Vec3> pts = grid.shortcut(centres, 1.5);
        if (pts.empty())
            return false;
        pts.insert(pts.begin(), position);
        if (!startCheckFlight(t, pts, yaw, velocity, gainVolume, arrivalYaw, rec))
            return false;
        goalSource_ = source;
        rec.action = source == GoalSource::CompletionGate ? LoopAction::CompletionGate
                                                          : LoopAction::CompletionCheck;
        return true;
    }
}  // namespace hire::exploration
