// The exploration loop's trajectory side (paper IV-D): waypoints from the planner's path, the
// optimised B-spline or the polyline fallback, and the checks of the remaining trajectory.
#include <ompl/geometric/PathGeometric.h>
#include <cmath>

#include "hire/exploration/Explorer.h"
#include "hire/spaces/PositionYawStateSpace.h"
#include "hire/trajectory/BoxSweep.h"
#include "hire/trajectory/MapDistance.h"
#include "hire/trajectory/YawPlanner.h"

namespace hire::exploration
{
    using spaces::PositionYawStateSpace;

    Box3 Explorer::planningBounds() const
    {
        return si_->getStateSpace()->as<PositionYawStateSpace>()->bounds();
    }

    Vec3 Explorer::plannerStart(const Vec3 &position) const
    {
        ompl::base::ScopedState<PositionYawStateSpace> state(si_);
        auto valid = [&](const Vec3 &p)
        {
            PositionYawStateSpace::set(state.get(), p, 0.0);
            return si_->isValid(state.get());
        };
        if (valid(position))
            return position;
        // The nearest point, in 26 directions and quarter-voxel steps, out to the planning margin
        // plus half a voxel.
        const double step = 0.25 * map_->resolution();
        const double reach = (plannerHalf_ - robotHalf_.value_or(plannerHalf_)).maxCoeff() +
                             0.5 * map_->resolution();
        const int steps = int(std::ceil(reach / step));
        for (int k = 1; k <= steps; ++k)
            for (int dx = -1; dx <= 1; ++dx)
                for (int dy = -1; dy <= 1; ++dy)
                    for (int dz = -1; dz <= 1; ++dz)
                    {
                        const Vec3 dir(dx, dy, dz);
                        if (dir.isZero())
                            continue;
                        const Vec3 p = position + k * step * dir.normalized();
                        if (valid(p))
                            return p;
                    }
        return position;
    }

    void Explorer::solutionWaypoints(const Vec3 &position, double yaw, std::vector<Vec3> &pts,
                                     std::vector<double> &yaws) const
    {
        const auto &path = *pdef_->getSolutionPath()->as<ompl::geometric::PathGeometric>();
        pts.assign(1, position);
        yaws.assign(1, yaw);
        for (std::size_t i = 0; i < path.getStateCount(); ++i)
        {
            const Vec3 p = PositionYawStateSpace::position(path.getState(i));
            if (i == 0 && (p - position).norm() < 1e-6)
            {
                yaws.back() = PositionYawStateSpace::yaw(path.getState(i));
                continue;
            }
            pts.push_back(p);
            yaws.push_back(PositionYawStateSpace::yaw(path.getState(i)));
        }
        if (pts.size() == 1)  // the best view is where the robot is: turn on the spot
        {
            pts.push_back(position);
            yaws.push_back(yaws.back());
        }
    }

    double Explorer::leadIn(const std::vector<Vec3> &points, double startYaw,
                            const Vec3 &startVelocity) const
    {
        // The heading of the first segment that moves the robot.
        for (std::size_t i = 1; i < points.size(); ++i)
        {
            const Vec3 d = points[i] - points[0];
            if (d.head<2>().norm() < map_->resolution())
                continue;
            const double turn =
                std::abs(trajectory::wrapAngle(std::atan2(d.y(), d.x()) - startYaw));
            if (turn <= params_.blindTurn || startVelocity.norm() >= params_.leadInMaxSpeed ||
                (params_.blindTurnWhen == ExplorerParams::BlindTurnWhen::NearPeople &&
                 !peopleMayMeet()))
                return 0.0;
            return turn / params_.maxYawRate;
        }
        return 0.0;
    }

    Explorer::TrajectoryKind Explorer::startTrajectory(double t, const std::vector<Vec3> &points,
                                                       const std::vector<double> &yaws,
                                                       double startYaw, const Vec3 &startVelocity,
                                                       IterationRecord &rec)
    {
        trajectory::YawParams yawParams;
        yawParams.maxYawRate = params_.maxYawRate;
        const double length = polylineLength(points);
        escaping_ = false;
        askedAhead_ = false;
        // Where people have been seen, the camera looks along the flight (keepMotionInView).
        // Over the people (overflyClearance) nobody can walk into the robot: the planned yaw is
        // flown, as in a static world (HIRE seeds 1-10 of both people worlds with the rule kept
        // up there: 429 s and 340 s; without it 404 s and 324 s, no contact either way).
        auto lookAlong = [&](trajectory::Trajectory &traj)
        {
            if (peopleMayMeet())
                traj.keepMotionInView(params_.lookOffset, params_.lookSpeed, params_.checkPeriod,
                                      yawParams);
        };
        const double lead = leadIn(points, startYaw, startVelocity);
        const Vec3 velocity = lead > 0.0 ? Vec3::Zero() : startVelocity;
        if (params_.optimizeTrajectory && length > map_->resolution())
        {
            trajectory::TrajectoryProblem problem;
            problem.waypoints = points;
            problem.startVel = velocity;
            problem.startTime = t + lead;
            problem.distance = trajectory::boundedDistanceFunction(
                trajectory::mapDistanceFunction(*map_), planningBounds(),
                optimizer_.params().staticHardMargin);
            problem.people = checkedPeople();
            const trajectory::OptimizationResult result = optimizer_.plan(problem);
            rec.optimizerBudgetHits += result.budgetExceeded ? 1 : 0;
            if (result.success)
            {
                trajectory_ =
                    std::make_unique<trajectory::Trajectory>(trajectory::Trajectory::fromSpline(
                        result.spline, result.waypointTimes, yaws, startYaw, t, yawParams, lead));
                lookAlong(*trajectory_);
                // The optimiser checked the curve's clearance (a sphere inside the robot box);
                // a curve whose box cuts a known wall (past its end) gives way to the polyline,
                // which keeps to the planner's checked edges.
                if (keepIfClear(t))
                    return personConflict(t) ? TrajectoryKind::Failed : TrajectoryKind::Spline;
            }
        }
        trajectory::TrapezoidParams trapezoid;
        trapezoid.maxVel = params_.maxVelocity;
        trapezoid.maxAcc = params_.maxAcceleration;
        std::vector<Vec3> polyline = points;
        std::vector<double> polylineYaws = yaws;
        const double startSpeed = lead > 0.0 ? 0.0 : brakeFirst(polyline, polylineYaws, velocity);
        trajectory_ =
            std::make_unique<trajectory::Trajectory>(trajectory::Trajectory::fromWaypoints(
                polyline, polylineYaws, startYaw, t, trapezoid, yawParams, lead, startSpeed));
        lookAlong(*trajectory_);
        if (!keepIfClear(t))
            return TrajectoryKind::Failed;
        return personConflict(t) ? TrajectoryKind::Failed : TrajectoryKind::Polyline;
    }

    bool Explorer::keepIfClear(double t)
    {
        // Every trajectory is box-checked as it starts, the spline and its polyline fallback
        // alike (and the hover at the end, arrivalHold, with them). A blocked one flown would be
        // cancelled at the next tick, and the robot, having flown its first 0.1 s, would creep
        // on into what blocks it replan after replan: from a start beside a wall a polyline may
        // brake or join the path through a corner of it.
        if (!pathBlocked(t))
            return true;
        trajectory_.reset();
        return false;
    }

    double Explorer::brakeFirst(std::vector<Vec3> &points, std::vector<double> &yaws,
                                const Vec3 &velocity) const
    {
        // A polyline timed from rest where the robot flies at speed is tracked with an
        // overshoot of up to the braking distance, off the planner's checked edges and past its
        // margin (a contact in field.bt). The robot brakes along its velocity first, as it must,
        // and joins the path straight from where it stops when that segment is clear, else back
        // through where it was. At any speed: creeping below half a voxel of braking distance
        // was enough to graze an arch during a storm of replans (the tall tunnel). Only a stop
        // within a millimetre, a segment of no length, is left out.
        constexpr double kNoBraking = 1e-3;  // m
        const Vec3 stop = stoppingPoint(points.front(), velocity);
        if (points.size() < 2 || (stop - points.front()).norm() < kNoBraking)
            return 0.0;
        const Vec3 half = plannerHalf_;
        if (!map_->isSegmentFree(stop, points[1], half, UnknownPolicy::Occupied))
        {
            points.insert(points.begin() + 1, points.front());
            yaws.insert(yaws.begin() + 1, yaws.front());
        }
        points.insert(points.begin() + 1, stop);
        yaws.insert(yaws.begin() + 1, yaws.front());
        return velocity.norm();
    }

    bool Explorer::personConflict(double t)
    {
        Vec3 where;
        if (!tracker_.conflicts(*trajectory_, t, checkedPeople(), &where))
            return false;
        trajectory_.reset();
        conflictPoints_.push_back(where);
        return true;
    }

    bool Explorer::pathBlocked(double t) const
    {
        // The rest of the trajectory, sampled at the map resolution, must keep the robot box off
        // voxels now known occupied (trajectory::firstBoxContact). The first two voxels from the
        // start are where the robot was when it set off (a contact being left, see
        // Explorer::recover), not a new obstacle.
        if (!trajectory_ || !robotHalf_)
            return false;
        const double from = std::max(0.0, t - trajectory_->startTime());
        return trajectory::firstBoxContact(*trajectory_, *map_, *robotHalf_, from,
                                           map_->resolution() / params_.maxVelocity,
                                           2.0 * map_->resolution())
            .has_value();
    }

    bool Explorer::leadInLeavesPlannerSpace(double t, const Vec3 &velocity) const
    {
        const double local = t - trajectory_->startTime();
        const double step = map_->resolution() / params_.maxVelocity;
        const double until = std::min(trajectory_->duration(),
                                      local + velocity.norm() / params_.maxAcceleration + step);
        for (double tau = std::max(0.0, local); tau <= until; tau += step)
            if (!map_->isBoxFree(trajectory_->sample(tau).position, plannerHalf_,
                                 UnknownPolicy::Occupied))
                return true;
        return false;
    }
}  // namespace hire::exploration
