#ifndef HIRE_TESTS_PLANNERS_PLANNER_TEST_WORLD_H
#define HIRE_TESTS_PLANNERS_PLANNER_TEST_WORLD_H

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>
#include <memory>

#include "hire/map/OccupancyMap.h"
#include "hire/planners/hire/InformativeViewGoal.h"
#include "hire/spaces/PositionYawStateSpace.h"
#include "hire/validity/OctomapValidity.h"
#include "hire/validity/OctomapValidityChecker.h"

namespace hire::test
{
    /// A planner honours a termination condition of B seconds when it returns within
    /// B + kTerminationSlack: one that ignores it runs to its own limits, far longer. The slack is
    /// scheduling on a loaded machine (nbvp took 0.27 s for 0.2 s with 4 processes on 2 cores).
    constexpr double kTerminationSlack = 0.15;

    /// Wall-clock budget (s) for an iteration whose outcome, not its time, a test checks. HIRE's
    /// iteration ends when its stages' failure counts are used up, so a large budget costs nothing;
    /// 1 s timed out under the sanitizers with two tests running on 2 cores.
    constexpr double kIterationBudget = 60.0;

    /// The planner tests' common rig: a hand-made map, the R^3 x SO(2) space over its bounds with
    /// the OctoMap validity checker, and an exploration planner P solving towards an
    /// InformativeViewGoal on its own view gain (as the Explorer wires it).
    template <class P>
    struct PlannerTestWorld
    {
        /// A map over bounds, known free in knownFree and unknown elsewhere; obstacles may be added
        /// before makeSpace().
        void makeMap(const Box3 &bounds, const Box3 &knownFree)
        {
            MapParams p;
            p.bounds = bounds;
            map = std::make_shared<OccupancyMap>(p);
            map->setBox(knownFree, VoxelState::Free);
        }
        /// Space and validity (with the given robot box) over the map's bounds; call once the
        /// map is built.
        void makeSpace(const validity::CollisionBox &box = validity::CollisionBox())
        {
            space = std::make_shared<spaces::PositionYawStateSpace>(map->bounds());
            si = std::make_shared<ompl::base::SpaceInformation>(space);
            checker = validity::installOctomapValidity(si, map, box);
            si->setup();
        }
        /// Problem definition with the start and the view goal; sets the planner up.
        void attach(std::shared_ptr<P> p, const Vec3 &start, double minGain)
        {
            planner = std::move(p);
            pdef = std::make_shared<ompl::base::ProblemDefinition>(si);
            setStart(start, 0.0);
            P *raw = planner.get();
            pdef->setGoal(std::make_shared<planners::InformativeViewGoal>(
                si,
                [raw](const ompl::base::State *s)
                { return raw->viewGain(spaces::PositionYawStateSpace::position(s)); },
                minGain));
            planner->setProblemDefinition(pdef);
            planner->setup();
        }
        void setStart(const Vec3 &pos, double yaw)
        {
            pdef->clearStartStates();
            ompl::base::ScopedState<spaces::PositionYawStateSpace> s(si);
            spaces::PositionYawStateSpace::set(s.get(), pos, yaw);
            pdef->addStartState(s);
        }
        std::shared_ptr<ompl::geometric::PathGeometric> path() const
        {
            return std::dynamic_pointer_cast<ompl::geometric::PathGeometric>(
                pdef->getSolutionPath());
        }
        bool valid(const Vec3 &p) const
        {
            ompl::base::ScopedState<spaces::PositionYawStateSpace> s(si);
            spaces::PositionYawStateSpace::set(s.get(), p, 0);
            return si->isValid(s.get());
        }
        bool edgeFree(const Vec3 &a, const Vec3 &b) const
        {
            ompl::base::ScopedState<spaces::PositionYawStateSpace> s(si), t(si);
            spaces::PositionYawStateSpace::set(s.get(), a, 0);
            spaces::PositionYawStateSpace::set(t.get(), b, 0);
            return si->checkMotion(s.get(), t.get());
        }

        std::shared_ptr<OccupancyMap> map;
        std::shared_ptr<spaces::PositionYawStateSpace> space;
        ompl::base::SpaceInformationPtr si;
        std::shared_ptr<validity::OctomapValidityChecker> checker;
        std::shared_ptr<P> planner;
        ompl::base::ProblemDefinitionPtr pdef;
    };

    /// 12 x 6 x 2.5 m, known free but for an unknown floor patch (x 5-7, y 2-4, z < 0.3), with
    /// the planner's floor raised to floorZ (the exploration loop does so over the people,
    /// ExplorerParams::overflyClearance) and the robot at (1, 3, floorZ + 0.1).
    template <class P>
    struct RaisedFloorWorld : PlannerTestWorld<P>
    {
        explicit RaisedFloorWorld(double floorZ)
        {
            const Box3 all(Vec3::Zero(), Vec3(12, 6, 2.5));
            this->makeMap(all, all);
            this->map->setBox(Box3(Vec3(5, 2, 0), Vec3(7, 4, 0.3)), VoxelState::Unknown);
            this->map->takeChanges();
            this->makeSpace();
            Box3 b = this->space->bounds();
            b.min().z() = floorZ;
            this->space->setBounds(b);
            this->attach(std::make_shared<P>(this->si, this->map), Vec3(1, 3, floorZ + 0.1), 1.0);
        }
    };
}  // namespace hire::test

#endif
