// Altitude separation from the people (ExplorerParams::overflyClearance; ours, beyond the paper's
// IV-D): a person walks on the floor and cannot walk into a robot above its head, so once people
// are seen and the bounds leave room, the robot climbs over the tallest of them and the planner
// plans only there. When the planner finds nothing more up there (overflyRelease), it gets its
// bounds back, away from where people were seen (PeopleZone): a level camera above the people's
// heads misses the rooms' low parts (the soak's false completions in offices with walkers).
#include <cmath>

#include "hire/exploration/Explorer.h"
#include "hire/spaces/PositionYawStateSpace.h"

namespace hire::exploration
{
    using spaces::PositionYawStateSpace;

    namespace
    {
        /// Horizontal distances of the climb's end from the stopping point: straight up, then
        /// this many rings out to overflyReach.
        constexpr int kClimbRings = 6;
    }  // namespace

    void Explorer::noteOverflyAltitude()
    {
        if (params_.overflyClearance <= 0.0 || !peopleSeen() || !robotHalf_ ||
            overflight_ == Overflight::Released)
            return;
        // The planner's box (robot + planning margin) overflyClearance above the tallest person,
        // below the top of the bounds by a voxel at least (room to plan in).
        const double altitude = peopleTop_ + params_.overflyClearance + plannerHalf_.z();
        const double top =
            std::min(planningBounds().max().z(), map_->bounds().max().z() - plannerHalf_.z()) -
            map_->resolution();
        if (altitude > top || (overflight_ != Overflight::None && altitude <= overflyAltitude_))
            return;
        if (overflight_ == Overflight::None)
            boundBelowOverflight_ = planningBounds().min().z();
        // Over a lower altitude, the bounds stay raised to it until the robot is at this one.
        overflyAltitude_ = altitude;
        overflight_ = Overflight::Below;
    }

    void Explorer::setLowerBound(double z)
    {
        auto *space = si_->getStateSpace()->as<PositionYawStateSpace>();
        Box3 bounds = space->bounds();
        const bool raised = z > bounds.min().z();
        bounds.min().z() = z;
        space->setBounds(bounds);
        if (raised)
            planner_->clear();  // its roadmap or tree holds states below the new bound
    }

    void Explorer::recordOverflight(double t, LoopAction action)
    {
        IterationRecord rec;
        rec.time = t;
        rec.reason = ReplanReason::Overfly;
        rec.action = action;
        records_.push_back(rec);
    }

    bool Explorer::releaseOverflight(double t)
    {
        if (!params_.overflyRelease || !overflightPending())
            return false;
        setLowerBound(boundBelowOverflight_);  // never above the current bound
        const bool wasOver = overflight_ == Overflight::Over;
        overflight_ = Overflight::Released;
        if (peopleZone_ && params_.peopleZoneRadius > 0.0)
        {
            peopleZone_->setCeiling(overflyAltitude_);
            checker_->setExclusion(peopleZone_);
            // Planned below the altitude (never up there, or up at a lower one), the roadmap or
            // tree may hold states in the zone now: they are dropped. Over it, none are below.
            if (!wasOver)
                planner_->clear();
        }
        recordOverflight(t, LoopAction::Descent);
        return true;
    }

    bool Explorer::overfly(double t, const Vec3 &position, const Vec3 &velocity, double yaw)
    {
        // Released: a robot hovering in the people's height band is met by a walker coming from
        // behind (the camera sees 86 degrees ahead); it waits for its next flight above them.
        if (overflight_ == Overflight::Released)
            return climbWhenDue(t, position, velocity, yaw, trajectory_ != nullptr);
        if (!overflightPending() || !robotHalf_)
            return false;
        // Half a voxel of tracking error below the altitude still counts as at it (the planner's
        // start moves onto the bound, Explorer::plannerStart; the climb ends half a voxel above).
        if (overflight_ == Overflight::Below &&
            position.z() >= overflyAltitude_ - 0.5 * map_->resolution())
        {
            setLowerBound(std::max(planningBounds().min().z(), overflyAltitude_));
            overflight_ = Overflight::Over;
        }
        // Not while the take-off turn, a side-step or a climb is under way.
        return climbWhenDue(t, position, velocity, yaw, trajectory_ && path_.empty());
    }

    bool Explorer::climbWhenDue(double t, const Vec3 &position, const Vec3 &velocity, double yaw,
                                bool busy)
    {
        if (busy || position.z() >= overflyAltitude_ - 0.5 * map_->resolution() ||
            t - lastClimbTry_ < params_.checkPeriod)
            return false;
        lastClimbTry_ = t;
        if (!moveToAltitude(t, position, velocity, yaw))
            return false;
        ++overflyClimbs_;
        recordOverflight(t, LoopAction::Climb);
        return true;
    }

    bool Explorer::moveToAltitude(double t, const Vec3 &position, const Vec3 &velocity, double yaw)
    {
        if (overflight_ == Overflight::None || !robotHalf_)
            return false;
        const Vec3 stop = stoppingPoint(position, velocity);
        const double rise = overflyAltitude_ + 0.5 * map_->resolution() - stop.z();
        // The shortest move that passes the loop's people check (it is checked, like a side-step,
        // against everyone's prediction): ring by ring outwards, so that the checks stop at the
        // first ring with one (the loop tries every check period while the robot is below).
        const int rings = params_.overflyReach > 0.0 ? kClimbRings : 0;
        // A climb lasts longer than a walker takes to turn at the end of its walk, and it ends
        // just above the people's heads: it is also checked against where each of them could be
        // had it turned (a walker turning at its waypoint met a climb that had crossed its line
        // behind it, 0.35 m below the altitude: test_explorer_overfly, once goal selection kept
        // the robot beside that line).
        const DynamicObstacles turnable = tracker_.turnable();
        std::unique_ptr<trajectory::Trajectory> move;
        for (int ring = 0; ring <= rings && !move; ++ring)
        {
            const double r = params_.overflyReach * ring / kClimbRings;
            std::vector<Vec3> moves;
            for (int k = 0; k < (ring == 0 ? 1 : params_.escapeDirections); ++k)
            {
                const double a = 2.0 * M_PI * k / params_.escapeDirections;
                moves.emplace_back(r * std::cos(a), r * std::sin(a), rise);
            }
            // A conflicting move scores -infinity and is never chosen.
            double score = -kInfinity;
            move = bestSideStep(
                t, position, velocity, yaw, moves, 0.0, params_.escapeMargin,
                [&](const trajectory::Trajectory &c, const Vec3 &q)
                {
                    return tracker_.conflicts(c, t) || tracker_.conflicts(c, t, turnable)
                               ? -kInfinity
                               : -(q - stop).norm();
                },
                score);
        }
        if (!move)
            return false;
        // Flown as a side-step: a person conflict on the way makes the robot side-step if that
        // beats flying on, not replan (a replan stopped a climb halfway up, in the people's
        // height band, and a walker reached it: corridor_dynamic_9 seed 7 at 18.2 s).
        flySideStep(std::move(move), true);
        return true;
    }
}  // namespace hire::exploration
