// A scripted planner and the exploration loop around it, without the simulator: the robot tracks
// its reference perfectly and no sensor adds to the map (test_explorer_completion,
// test_explorer_motion).
#ifndef HIRE_TESTS_EXPLORATION_SCRIPTED_VIEWS_H
#define HIRE_TESTS_EXPLORATION_SCRIPTED_VIEWS_H

#include <ompl/base/Planner.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>
#include <algorithm>
#include <functional>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "hire/exploration/Explorer.h"
#include "hire/spaces/PositionYawStateSpace.h"
#include "hire/validity/OctomapValidity.h"

namespace hire::test
{
    using exploration::ExplorerParams;
    using spaces::PositionYawStateSpace;

    /// A planner that flies to a fixed list of views, one per solve(), each rated informative
    /// until the list is used up; then it finds nothing (ABORT) and says exploration is complete.
    class ScriptedViews : public ompl::base::Planner, public planners::ExplorationPlanner
    {
    public:
        ScriptedViews(const ompl::base::SpaceInformationPtr &si, std::vector<Vec3> views)
            : Planner(si, "ScriptedViews"), views_(std::move(views))
        {
        }

        using ompl::base::Planner::solve;
        ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &) override
        {
            starts.push_back(PositionYawStateSpace::position(
                pdef_->getStartState(pdef_->getStartStateCount() - 1)));
            if (next_ >= views_.size())
            {
                complete_ = true;
                return ompl::base::PlannerStatus::ABORT;
            }
            publish(views_[next_++]);
            return ompl::base::PlannerStatus::EXACT_SOLUTION;
        }

        /// Once, when the view just published is blocked: a path to `alternative` instead.
        void offerAlternative(const Vec3 &alternative) { alternative_ = alternative; }
        bool reselect(const std::vector<Vec3> &blocked, double radius) override
        {
            blockedSeen.insert(blockedSeen.end(), blocked.begin(), blocked.end());
            const bool lastBlocked =
                std::any_of(blocked.begin(), blocked.end(),
                            [&](const Vec3 &b) { return (b - last_).norm() <= radius; });
            if (!alternative_ || !lastBlocked)
                return false;
            publish(*alternative_);
            alternative_.reset();
            return true;
        }

        void notifyMapChanges(const std::vector<VoxelChange> &) override {}
        void notifyFlownPath(const std::vector<Vec3> &) override {}
        bool explorationComplete() const override { return complete_; }
        planners::ComponentTimes componentTimes() const override { return {}; }
        /// Every view stays informative (1 m^3 at 0.1 m), so no goal is abandoned on the way,
        /// except the one made uninformative (below minInformationGain).
        double viewGain(const Vec3 &p) const override
        {
            ++gainQueries;
            if (informativeBeyond)
                return p.x() > *informativeBeyond ? 1000.0 : 10.0;
            if (informativeNear)
                return (p - informativeNear->first).norm() <= informativeNear->second ||
                               (farView && (p - *farView).norm() <= 0.5)
                           ? 1000.0
                           : 10.0;
            if (richBeyond)
                return p.x() > *richBeyond ? 10000.0 : 1000.0;
            if (richAbove && p.z() > richAbove->z() && (p - *richAbove).head<2>().norm() < 1.0)
                return 10000.0;
            return uninformative && (p - *uninformative).norm() < 1e-6 ? 10.0 : 1000.0;
        }
        double minInformationGain() const override { return 50.0; }
        bool replansOnTheWay() const override { return onTheWay; }
        void retireViewsNear(const Vec3 &p, double /*radius*/) override { retired.push_back(p); }

        std::size_t flownTo() const { return next_; }
        std::vector<Vec3> starts;            ///< every solve() call's start position
        bool onTheWay{true};                 ///< what replansOnTheWay() answers
        std::vector<Vec3> retired;           ///< every retireViewsNear() call's point
        std::vector<Vec3> blockedSeen;       ///< every point reselect() was told to avoid
        mutable std::size_t gainQueries{0};  ///< viewGain() calls
        std::optional<Vec3> uninformative;   ///< a view whose gain is below the threshold
        /// When set, only views beyond this x are informative (and uninformative is ignored).
        std::optional<double> informativeBeyond;
        /// When set (centre, radius), only views within radius of centre, or within 0.5 m of
        /// farView when that is set, are informative (1 m^3).
        std::optional<std::pair<Vec3, double>> informativeNear;
        std::optional<Vec3> farView;
        /// When set, views beyond this x gain 10 m^3, the others 1 m^3.
        std::optional<double> richBeyond;
        /// When set, views less than 1 m from it horizontally and higher up gain 10 m^3.
        std::optional<Vec3> richAbove;

    private:
        /// A straight path from the latest start state to goal, as the solution.
        void publish(const Vec3 &goal)
        {
            const ompl::base::State *start = pdef_->getStartState(pdef_->getStartStateCount() - 1);
            auto path = std::make_shared<ompl::geometric::PathGeometric>(si_);
            path->append(start);
            ompl::base::State *s = si_->allocState();
            PositionYawStateSpace::set(s, goal, 0.0);
            path->append(s);
            si_->freeState(s);
            pdef_->clearSolutionPaths();
            pdef_->addSolutionPath(path, false, 0.0, getName());
            last_ = goal;
        }

        std::vector<Vec3> views_;
        std::optional<Vec3> alternative_;
        Vec3 last_{Vec3::Zero()};
        std::size_t next_{0};
        bool complete_{false};
    };

    /// A 10 x 4 x 3 m box, known free inside (no sensor ever adds to it: every goal is
    /// unproductive), and the loop driven with perfect tracking of its reference.
    struct Rig
    {
        std::shared_ptr<OccupancyMap> map;
        ompl::base::SpaceInformationPtr si;
        std::shared_ptr<ScriptedViews> planner;
        std::unique_ptr<exploration::Explorer> explorer;
        ReferenceState ref;

        Rig(const std::vector<Vec3> &views, const ExplorerParams &params)
        {
            MapParams mp;
            mp.bounds = Box3(Vec3::Zero(), Vec3(10, 4, 3));
            map = std::make_shared<OccupancyMap>(mp);
            map->setBox(Box3(Vec3(0.3, 0.3, 0.3), Vec3(9.7, 3.7, 2.7)), VoxelState::Free);
            auto space = std::make_shared<spaces::PositionYawStateSpace>(mp.bounds);
            si = std::make_shared<ompl::base::SpaceInformation>(space);
            validity::installOctomapValidity(si, map);
            si->setup();
            planner = std::make_shared<ScriptedViews>(si, views);
            explorer = std::make_unique<exploration::Explorer>(map, si, planner, params);
            ref.position = Vec3(1.0, 2.0, 1.0);
        }

        /// Runs until the explorer declares completion or simulated time `until`; beforeUpdate
        /// (if any) runs before each update (e.g. to report people).
        void run(double until, const std::function<void(double)> &beforeUpdate = nullptr)
        {
            for (double t = 0.0; t < until && !explorer->complete(); t += 0.05)
            {
                if (beforeUpdate)
                    beforeUpdate(t);
                ref = explorer->update(t, ref.position, ref.velocity, ref.yaw);
            }
        }
    };

    inline ExplorerParams quietLoop()
    {
        ExplorerParams ep;
        ep.initialSpin = false;
        // The people here test the module at their height (cool-down, freeze, re-selection); the
        // 3 m box would leave room to fly over them (test_explorer_overfly).
        ep.overflyClearance = 0.0;
        // Each goal is flown to its arrival, whose outcome the completion cases judge; the
        // replan before the arrival has its own cases (test_explorer_motion).
        ep.replanAhead = 0.0;
        return ep;
    }
}  // namespace hire::test

#endif
