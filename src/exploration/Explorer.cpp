#include "hire/exploration/Explorer.h"
#include "hire/core/Stopwatch.h"

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/geometric/PathGeometric.h>
#include <algorithm>
#include <cmath>
#include <tuple>

#include "hire/planners/hire/InformativeViewGoal.h"
#include "hire/spaces/PositionYawStateSpace.h"

namespace hire::exploration
{
    using spaces::PositionYawStateSpace;

    namespace
    {
        ExplorerParams withLimits(ExplorerParams p)
        {
            p.validate();
            p.optimizer.maxVel = p.maxVelocity;
            p.optimizer.maxAcc = p.maxAcceleration;
            return p;
        }
    }  // namespace

    Explorer::Explorer(std::shared_ptr<OccupancyMap> map, ompl::base::SpaceInformationPtr si,
                       ompl::base::PlannerPtr planner, ExplorerParams params)
        : map_(std::move(map)),
          si_(std::move(si)),
          planner_(std::move(planner)),
          params_(withLimits(params)),
          optimizer_(params_.optimizer),
          tracker_(params_.people),
          enclosed_(params_.enclosed)
    {
        if (!map_ || !si_ || !planner_)
            throw InvalidInput("Explorer needs a map, space information and a planner");
        exploration_ = dynamic_cast<planners::ExplorationPlanner *>(planner_.get());
        if (exploration_ == nullptr)
            throw InvalidInput("planner " + planner_->getName() +
                               " does not implement ExplorationPlanner");
        pdef_ = std::make_shared<ompl::base::ProblemDefinition>(si_);
        auto *ep = exploration_;
        pdef_->setGoal(std::make_shared<planners::InformativeViewGoal>(
            si_,
            [ep](const ompl::base::State *s)
            { return ep->viewGain(PositionYawStateSpace::position(s)); },
            exploration_->minInformationGain()));
        planner_->setProblemDefinition(pdef_);
        checker_ = std::dynamic_pointer_cast<validity::OctomapValidityChecker>(
            si_->getStateValidityChecker());
        if (checker_)
        {
            robotHalf_ = checker_->box().halfExtents();
            plannerHalf_ = checker_->checkedHalfExtents();
            peopleZone_ = std::make_shared<PeopleZone>(map_->bounds(), 2.0 * map_->resolution(),
                                                       params_.peopleZoneRadius);
        }
        if (!planner_->isSetup())
            planner_->setup();
    }

    void Explorer::integrateDepth(const DepthImage &image, const CameraIntrinsics &intrinsics,
                                  const Eigen::Isometry3d &T_world_body, double t)
    {
        const auto t0 = SteadyClock::now();
        insertDepth(image, intrinsics, T_world_body, t);
        mappingMs_.push_back(millisecondsSince(t0));
    }

    void Explorer::insertDepth(const DepthImage &image, const CameraIntrinsics &intrinsics,
                               const Eigen::Isometry3d &T_world_body, double t)
    {
        const Eigen::Isometry3d T_world_optical = T_world_body * opticalToBody();
        tracker_.observe(image, intrinsics, T_world_optical, t, params_.depthMaxRange);
        if (!tracker_.empty() && params_.depthMinRange > 0.0 && image.width == intrinsics.width &&
            image.height == intrinsics.height &&
            image.depth.size() == std::size_t(image.width) * image.height)
        {
            DepthImage masked = image;
            const float ignored = float(0.5 * params_.depthMinRange);
            for (int v = 0; v < image.height; ++v)
                for (int u = 0; u < image.width; ++u)
                {
                    const float d = image.at(u, v);
                    if (!(d > 0.0f) || !std::isfinite(d))
                        continue;
                    const Vec3 q((u + 0.5 - intrinsics.cx) / intrinsics.fx * d,
                                 (v + 0.5 - intrinsics.cy) / intrinsics.fy * d, d);
                    if (tracker_.isOnPerson(T_world_optical * q, t))
                        masked.at(u, v) = ignored;
                }
            map_->insertDepthImage(masked, intrinsics, T_world_optical, params_.depthMinRange,
                                   params_.depthMaxRange);
            return;
        }
        map_->insertDepthImage(image, intrinsics, T_world_optical, params_.depthMinRange,
                               params_.depthMaxRange);
        if (params_.viewNotePeriod > 0.0 && t - lastViewNote_ >= params_.viewNotePeriod)
        {
            lastViewNote_ = t;
            const Eigen::Matrix3d R = T_world_body.rotation();
            noteViewTaken(T_world_body.translation(), std::atan2(R(1, 0), R(0, 0)));
        }
    }

    void Explorer::noteViewTaken(const Vec3 &position, double yaw)
    {
        // Not with people about: depth pixels on tracked people are not mapped, and what they
        // hide stays unknown.
        if (tracker_.empty())
            exploration_->notifyViewTaken(position, yaw);
    }

    void Explorer::retireViews(const Vec3 &p, double gained)
    {
        exploration_->retireViewsNear(p, params_.stallRadius);
        retiredViews_.push_back({p, goalGain_, gained});
    }

    void Explorer::setPeople(const DynamicObstacles &people, double now)
    {
        tracker_.update(people, now);
        for (const DynamicObstacle &o : people)
        {
            peopleTop_ = std::max(peopleTop_, o.position.z() + 0.5 * o.size.z());
            if (peopleZone_)
                peopleZone_->mark(o.position, 0.5 * std::max(o.size.x(), o.size.y()));
        }
        noteOverflyAltitude();
    }

    void Explorer::integrateCloud(const std::vector<Vec3> &points, const Vec3 &origin)
    {
        map_->insertPointCloud(points, origin, params_.depthMaxRange);
    }

    ReferenceState Explorer::hover(double t) const
    {
        ReferenceState r;
        r.time = t;
        r.position = hoverPosition_;
        std::tie(r.yaw, r.yawRate) = watchYaw(t);
        return r;
    }

    void Explorer::takeOff(double t, const Vec3 &position, double yaw)
    {
        // M_init: the space the robot occupies at take-off is free (it stands there), at least
        // the box the planner checks its start with, and half a voxel more (so that no voxel the
        // start's box touches is left unknown by rounding at its faces).
        const Vec3 half = params_.takeoffClearance.cwiseMax(
            plannerHalf_ + Vec3::Constant(0.5 * map_->resolution()));
        map_->setBox(Box3(position - half, position + half), VoxelState::Free);
        started_ = true;
        lastGoalFlight_ = t;
        hoverPosition_ = position;
        hoverYaw_ = yaw;
        hoverSince_ = t;
        if (!params_.initialSpin)
            return;
        // A full turn on the spot, at the yaw-rate limit, in four quarter turns.
        std::vector<Vec3> pts(5, position);
        std::vector<double> yaws;
        for (int k = 0; k <= 4; ++k)
            yaws.push_back(yaw + k * 0.5 * M_PI);
        IterationRecord rec;
        startTrajectory(t, pts, yaws, yaw, Vec3::Zero(), rec);
        rec.time = t;
        rec.action = LoopAction::Spin;
        rec.reason = ReplanReason::TakeOff;
        records_.push_back(rec);
    }

    std::optional<ReplanReason> Explorer::replanReason(double t, const Vec3 &position,
                                                       const Vec3 &velocity, double yaw)
    {
        if (!trajectory_)
        {
            if (t - lastPlan_ >= params_.idleReplanPeriod)
                return ReplanReason::NoTrajectory;
            return std::nullopt;
        }
        if (t >= trajectory_->endTime())
            return ReplanReason::GoalReached;
        if (t - lastCheck_ < params_.checkPeriod)
            return std::nullopt;
        lastCheck_ = t;
        const bool conflict = tracker_.conflicts(*trajectory_, t, checkedPeople());
        if (conflict && escaping_)
        {
            escapes_ += escape(t, position, velocity, yaw) ? 1 : 0;
            return std::nullopt;
        }
        if (conflict)
            return ReplanReason::PersonConflict;
        if (pathBlocked(t))
            return ReplanReason::PathBlocked;
        // A gate is flown to for the unknown voxels beyond it, not for its own view's gain.
        if (t - lastInformativeCheck_ >= params_.informativeCheckPeriod && !path_.empty() &&
            goalSource_ != GoalSource::CompletionGate)
        {
            lastInformativeCheck_ = t;
            if (exploration_->viewGain(path_.back()) < exploration_->minInformationGain())
                return ReplanReason::GoalNotInformative;
        }
        if (params_.replanAhead > 0.0 && exploration_->replansOnTheWay() && !askedAhead_ &&
            !escaping_ && !path_.empty() && goalSource_ == GoalSource::Planner &&
            t >= trajectory_->curveEndTime() - params_.replanAhead)
        {
            askedAhead_ = true;
            return ReplanReason::Arriving;
        }
        return std::nullopt;
    }

    ReferenceState Explorer::update(double t, const Vec3 &position, const Vec3 &velocity,
                                    double yaw)
    {
        requireFinite(position, "robot position");
        requireFinite(velocity, "robot velocity");
        if (!std::isfinite(yaw) || !std::isfinite(t))
            throw InvalidInput("robot yaw and time must be finite");
        backtrack_.add(t, position);
        flown_.push_back(position);
        if (!started_)
            takeOff(t, position, yaw);
        // The space the robot's body occupies is free (it is there): a person the tracker missed,
        // or a grazing measurement, mapped onto it must not block every path from here.
        if (robotHalf_ && !map_->isBoxFree(position, *robotHalf_, UnknownPolicy::Free))
            map_->setBox(Box3(position - *robotHalf_, position + *robotHalf_), VoxelState::Free);
        if (trajectory_ && !path_.empty() && !unfrozen_)
            lastGoalFlight_ = t;
        if (complete_ || overfly(t, position, velocity, yaw))
            return guardedReference(t, position, velocity, yaw);

        const std::optional<ReplanReason> reason = replanReason(t, position, velocity, yaw);
        if (reason == ReplanReason::GoalReached)
            blockedInARow_ = 0;
        if (reason == ReplanReason::PathBlocked && ++blockedInARow_ > params_.recoverAfter &&
            recover(t, position, velocity, yaw))
        {
            blockedInARow_ = 0;
            IterationRecord rec;
            rec.time = t;
            rec.reason = *reason;
            rec.action = LoopAction::Recovery;
            records_.push_back(rec);
        }
        else if (reason == ReplanReason::Arriving)
            replanAhead(t, position, velocity, yaw);
        else if (reason)
            replan(t, position, velocity, yaw, *reason);
        return guardedReference(t, position, velocity, yaw);
    }

    ReferenceState Explorer::guardedReference(double t, const Vec3 &position, const Vec3 &velocity,
                                              double yaw)
    {
        if (!trajectory_ && t - lastEscapeCheck_ >= params_.checkPeriod)
        {
            lastEscapeCheck_ = t;
            if (hoverThreatened(t) && escape(t, position, velocity, yaw))
                ++escapes_;
        }
        if (trajectory_ && complete_ && t >= trajectory_->endTime())
        {
            const ReferenceState end = trajectory_->sample(trajectory_->duration());
            hoverPosition_ = end.position;
            hoverYaw_ = end.yaw;
            hoverSince_ = t;
            trajectory_.reset();  // a side-step after completion ends in a hover
        }
        if (!trajectory_)
            return hover(t);
        return trajectory_->sample(t - trajectory_->startTime());
    }

    ompl::base::PlannerStatus Explorer::startIteration(double t, const Vec3 &position, double yaw,
                                                       ReplanReason reason, IterationRecord &rec)
    {
        lastPlan_ = t;
        rec.time = t;
        rec.reason = reason;
        noteOutcome(t, position, yaw, reason);
        return plan(position, yaw, rec);
    }

    void Explorer::replan(double t, const Vec3 &position, const Vec3 &velocity, double yaw,
                          ReplanReason reason)
    {
        IterationRecord rec;
        const ompl::base::PlannerStatus status = startIteration(t, position, yaw, reason, rec);

        hoverPosition_ = position;
        hoverYaw_ = yaw;
        hoverSince_ = t;
        trajectory_.reset();
        path_.clear();
        const bool solved =
            status == ompl::base::PlannerStatus::EXACT_SOLUTION && pdef_->getSolutionPath();
        if (solved)
        {
            emptyIterations_ = 0;
            resetCheckTries();
        }
        else if (exploration_->explorationComplete() && ++emptyIterations_ >= params_.completeAfter)
        {
            if (params_.completionCheck && flyToRemainingView(t, position, velocity, yaw, rec))
            {
                emptyIterations_ = 0;
                records_.push_back(rec);
                return;
            }
            if (releaseOverflight(t))
                emptyIterations_ = 0;  // the planner starts again with the whole height
            else
                complete_ = true;
        }
        const auto t1 = SteadyClock::now();
        flyToGoal(t, position, velocity, yaw, solved, FlightStart::Here, rec);
        if (!trajectory_)
            unfrozen_ = false;  // side-steps are checked against everyone's prediction
        rec.trajectoryMs = millisecondsSince(t1);
        // A start the planner cannot use (its box, grown by the planning margin, touches a wall
        // the robot drifted to, and no roadmap node is near to plan from instead): no trajectory
        // came of it, so move away from the obstacles as after a contact, or the robot would
        // hover there for good.
        // Over the people the side-steps' 1 m may not reach a usable start (the planner's box,
        // 0.3 m from a wall voxel mapped after the climb, hung corridor_dynamic_9 seed 10 there
        // for the rest of the mission): the moves to the altitude reach farther.
        if (status == ompl::base::PlannerStatus::INVALID_START &&
            (recover(t, position, velocity, yaw) ||
             ((overflight_ == Overflight::Over || overflight_ == Overflight::Released) &&
              moveToAltitude(t, position, velocity, yaw))))
            rec.action = LoopAction::Recovery;
        records_.push_back(rec);
    }

    void Explorer::replanAhead(double t, const Vec3 &position, const Vec3 &velocity, double yaw)
    {
        IterationRecord rec;
        const ompl::base::PlannerStatus status =
            startIteration(t, position, yaw, ReplanReason::Arriving, rec);
        // flyToGoal replaces the trajectory even when it fails; the goal (path_, goalGain_,
        // knownAtGoalFlight_) only when a new flight begins (beginGoalFlight).
        std::unique_ptr<trajectory::Trajectory> flying = std::move(trajectory_);
        const bool flyingUnfrozen = unfrozen_;
        const std::optional<Vec3> next = solutionGoal(status);
        if (next && !sameGoal(*next, path_.back()))
        {
            const auto t1 = SteadyClock::now();
            flyToGoal(t, position, velocity, yaw, true, FlightStart::OnTheWay, rec);
            rec.trajectoryMs = millisecondsSince(t1);
        }
        if (!trajectory_)
        {
            // The same goal, none, or nothing safe from the people: the flight goes on, and its
            // arrival is judged on all it saw since it began.
            trajectory_ = std::move(flying);
            unfrozen_ = flyingUnfrozen;
            askedAhead_ = true;
            rec.action = LoopAction::FlewOn;
        }
        records_.push_back(rec);
    }

    void Explorer::beginGoalFlight(double t, const std::vector<Vec3> &pts, double gainVolume,
                                   TrajectoryKind kind, IterationRecord &rec)
    {
        rec.spline = kind == TrajectoryKind::Spline;
        path_ = pts;
        goalGain_ = gainVolume;
        rec.goal = pts.back();
        rec.goalGain = gainVolume;
        lastInformativeCheck_ = t;
        knownAtGoalFlight_ = map_->knownVoxelCount();
    }

    std::optional<Vec3> Explorer::solutionGoal(ompl::base::PlannerStatus status) const
    {
        if (status != ompl::base::PlannerStatus::EXACT_SOLUTION || !pdef_->getSolutionPath())
            return std::nullopt;
        const auto &path = *pdef_->getSolutionPath()->as<ompl::geometric::PathGeometric>();
        if (path.getStateCount() == 0)
            return std::nullopt;
        return PositionYawStateSpace::position(path.getState(path.getStateCount() - 1));
    }

    void Explorer::noteOutcome(double t, const Vec3 &position, double yaw, ReplanReason reason)
    {
        // A goal reached whose view added almost nothing (e.g. its predicted unknown voxels lie
        // inside an obstacle whose surface the map never closed): the planner is told not to
        // choose views around it again. That is all: the mission ends when the planner finds
        // nothing informative (replan), not after a count of such goals, which cut missions short
        // where predicted gains overrate what a view sees (the maze's thin unseen walls).
        const bool arrived = reason == ReplanReason::GoalReached && !path_.empty();
        // What the map gained since the last iteration (m^3): the previous record's outcome
        // (expected against obtained).
        const double voxel = map_->voxelVolume();
        const double sinceIteration =
            (double(map_->knownVoxelCount()) - double(knownAtIteration_)) * voxel;
        // What the flight to the goal gained: the same but after a replanAhead that flew on.
        const double gained =
            (double(map_->knownVoxelCount()) - double(knownAtGoalFlight_)) * voxel;
        if (!records_.empty())
        {
            records_.back().gainedVolume = sinceIteration;
            records_.back().flownLength = polylineLength(flown_);
            records_.back().backtrackLength = backtrack_.total() - backtrackAtIteration_;
        }
        const bool checkFlight = goalSource_ != GoalSource::Planner;
        goalSource_ = GoalSource::Planner;
        if (arrived)
        {
            conflictsAtGoal_ = 0;
            lastGoalFlight_ = t;  // also the end of flying against the people's own boxes
            const bool unproductive =
                gained < std::max(params_.stallVolume, params_.stallFraction * goalGain_);
            if (checkFlight)
                noteCheckOutcome(unproductive);
            if (unproductive)
                retireViews(path_.back(), gained);
            noteViewTaken(position, yaw);
        }
        // A goal cancelled because its view gain fell below the threshold, and chosen again at
        // once, retires the views around it: frontier's goal choice does not use that gain, and
        // chose and cancelled one 0.027 m^3 view 1555 times in a row (floorplan2_dynamic_5, every
        // seed, at cf57bd0). Not at the first cancel: retiring then changed HIRE, which does not
        // choose such a goal again, for the worse (10 runs per dynamic world: 13 contacts with
        // people instead of 8).
        if (reason == ReplanReason::GoalNotInformative && !path_.empty())
        {
            if (checkFlight)
                noteCheckOutcome(true);
            if (uninformativeGoal_ && sameGoal(*uninformativeGoal_, path_.back()))
                retireViews(path_.back(), gained);
            uninformativeGoal_ = path_.back();
        }
        if (reason == ReplanReason::PersonConflict && !path_.empty())
            noteConflict(t, path_.back());
    }

    ompl::base::PlannerStatus Explorer::plan(const Vec3 &position, double yaw, IterationRecord &rec)
    {
        if (rec.time - lastEnclosed_ >= params_.enclosed.period)
        {
            lastEnclosed_ = rec.time;
            enclosed_.apply(*map_);
        }
        knownAtIteration_ = map_->knownVoxelCount();
        exploration_->notifyMapChanges(map_->takeChanges());
        exploration_->notifyFlownPath(flown_);
        flown_.clear();
        backtrackAtIteration_ = backtrack_.total();

        pdef_->clearStartStates();
        pdef_->clearSolutionPaths();
        ompl::base::ScopedState<PositionYawStateSpace> start(si_);
        PositionYawStateSpace::set(start.get(), plannerStart(position), yaw);
        pdef_->addStartState(start);

        // The scans since the last plan reach the distance field here, not inside the planner's
        // and the optimiser's wall-clock budgets (in the maze a deferred update took 1.7 s).
        map_->updateDistanceField();
        const auto t0 = SteadyClock::now();
        const ompl::base::PlannerStatus status = planner_->solve(
            ompl::base::timedPlannerTerminationCondition(params_.plannerTimeBudget));
        rec.plannerMs = millisecondsSince(t0);
        rec.plannerBudgetHit = rec.plannerMs >= 1e3 * params_.plannerTimeBudget;
        rec.components = exploration_->componentTimes();
        rec.plannerStatus = status.asString();
        return status;
    }

    void Explorer::flyToGoal(double t, const Vec3 &position, const Vec3 &velocity, double yaw,
                             bool solved, FlightStart start, IterationRecord &rec)
    {
        // IV-D: when people block the trajectory, re-select another roadmap path (no collision
        // checks needed) rather than stopping; hover when nothing is feasible.
        // Goals refused: those on cool-down and those a tracked person walks into by the arrival.
        std::vector<Vec3> refusedGoals = cooledGoals(t);
        conflictPoints_.clear();
        unfrozen_ = params_.freezeTimeout > 0.0 && t - lastGoalFlight_ >= params_.freezeTimeout;
        for (int attempt = 0; solved && attempt <= params_.maxReselections; ++attempt)
        {
            std::vector<Vec3> pts;
            std::vector<double> yaws;
            solutionWaypoints(position, yaw, pts, yaws);
            const bool refused =
                std::any_of(refusedGoals.begin(), refusedGoals.end(),
                            [&](const Vec3 &g) { return sameGoal(g, pts.back()); });
            TrajectoryKind kind = refused ? TrajectoryKind::Failed
                                          : startTrajectory(t, pts, yaws, yaw, velocity, rec);
            if (kind != TrajectoryKind::Failed &&
                tracker_.inWayAtArrival(pts.back(), trajectory_->endTime()))
            {
                trajectory_.reset();
                kind = TrajectoryKind::Failed;
                refusedGoals.push_back(pts.back());
            }
            if (kind != TrajectoryKind::Failed && start == FlightStart::OnTheWay &&
                leadInLeavesPlannerSpace(t, velocity))
            {
                trajectory_.reset();  // the flight it would replace goes on (replanAhead)
                return;
            }
            if (kind != TrajectoryKind::Failed)
            {
                beginGoalFlight(t, pts, exploration_->viewGain(pts.back()) * map_->voxelVolume(),
                                kind, rec);
                unfreezes_ += unfrozen_ ? 1 : 0;
                return;
            }
            ++rec.reselections;
            pdef_->clearSolutionPaths();
            // The people's predicted positions, and where the refused trajectories met them.
            std::vector<Vec3> blocked = tracker_.blockedPoints(t);
            blocked.insert(blocked.end(), refusedGoals.begin(), refusedGoals.end());
            if (params_.avoidConflictPoints)
                blocked.insert(blocked.end(), conflictPoints_.begin(), conflictPoints_.end());
            solved = exploration_->reselect(blocked, tracker_.params().blockedRadius) &&
                     pdef_->getSolutionPath();
        }
    }

    void Explorer::noteConflict(double t, const Vec3 &goal)
    {
        if (conflictsAtGoal_ > 0 && sameGoal(goal, conflictGoal_))
            ++conflictsAtGoal_;
        else
        {
            conflictGoal_ = goal;
            conflictsAtGoal_ = 1;
        }
        if (conflictsAtGoal_ < params_.conflictRepeats || params_.conflictCooldown <= 0.0)
            return;
        cooled_.emplace_back(goal, t + params_.conflictCooldown);
        ++goalCooldowns_;
        conflictsAtGoal_ = 0;
    }

    bool Explorer::sameGoal(const Vec3 &a, const Vec3 &b) const
    {
        return (a - b).norm() <= tracker_.params().blockedRadius;
    }

    std::vector<Vec3> Explorer::cooledGoals(double t)
    {
        cooled_.erase(std::remove_if(cooled_.begin(), cooled_.end(),
                                     [t](const auto &c) { return c.second <= t; }),
                      cooled_.end());
        std::vector<Vec3> goals;
        for (const auto &c : cooled_)
            goals.push_back(c.first);
        return goals;
    }
}  // namespace hire::exploration
