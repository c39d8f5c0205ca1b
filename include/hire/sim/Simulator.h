#ifndef HIRE_SIM_SIMULATOR_H
#define HIRE_SIM_SIMULATOR_H

#include "hire/core/DynamicObstacle.h"
#include "hire/core/ParamTable.h"
#include "hire/core/ReferenceState.h"
#include "hire/map/DepthImage.h"
#include "hire/sim/CollisionMonitor.h"
#include "hire/sim/DepthCamera.h"
#include "hire/sim/PeopleDetector.h"
#include "hire/sim/UavModel.h"
#include "hire/sim/World.h"

namespace hire::sim
{
    /// Everything the simulation loop needs besides the world.
    struct SimulatorParams
    {
        double dt{0.01};  ///< physics step (s), range (0, 0.1]
        DepthCameraParams camera;
        PeopleDetectorParams detector;
        UavParams uav;
        CollisionMonitorParams monitor;
        /// Half of the robot collision box (m), each in (0, 5]; paper Table I: 0.5 x 0.5 x 0.3.
        Vec3 robotHalfExtents{0.25, 0.25, 0.15};

        /// Throws InvalidInput naming the first field out of range (sub-structs included).
        void validate() const;
        /// Keys, ranges and meanings of dt (the sub-structs have tables of their own).
        static const ParamTable<SimulatorParams> &table();
    };

    /**
     * The headless stand-in for the paper's Gazebo setup (Sec. V): a world whose people walk
     * with simulated time, a UAV model tracking the planner's reference, a depth camera and a
     * people detector at the camera rate, and collision accounting every physics step. The clock
     * is simulated (time = steps * dt), so one seed gives one result whatever the machine.
     *
     * Typical loop:
     *   while (...) { sim.step(ref); if (sim.cameraDue()) { img = sim.renderDepth();
     *                 people = sim.detectPeople(); ... } }
     */
    class Simulator
    {
    public:
        /// Takes the world, prepares its acceleration structures and puts the UAV at rest at
        /// world.start / world.startYaw; the first camera frame is due at time 0. Throws
        /// InvalidInput for bad parameters or geometry.
        Simulator(World world, const SimulatorParams &params = SimulatorParams());

        /// Advances one physics step: the UAV tracks ref, time moves on (and the people with
        /// it), the collision monitor checks the new pose.
        void step(const ReferenceState &ref);

        /// A camera frame is due (its period 1 / rateHz has elapsed since the last one).
        bool cameraDue() const;
        /// Renders the depth image at the current time and pose and marks the frame taken.
        DepthImage renderDepth();
        /// The people detector's output at the current time and pose (call with renderDepth).
        DynamicObstacles detectPeople();

        double time() const { return double(steps_) * params_.dt; }
        long steps() const { return steps_; }
        const UavModel &uav() const { return uav_; }
        const World &world() const { return world_; }
        const CollisionMonitor &monitor() const { return monitor_; }
        const DepthCamera &camera() const { return camera_; }
        const SimulatorParams &params() const { return params_; }
        /// Body pose of the UAV (the camera's mount).
        Eigen::Isometry3d pose() const { return uav_.pose(); }

    private:
        SimulatorParams params_;
        World world_;
        DepthCamera camera_;
        PeopleDetector detector_;
        UavModel uav_;
        CollisionMonitor monitor_;
        long steps_{0};
        long frames_{0};  ///< frames taken; frame k is due at k / rateHz
    };
}  // namespace hire::sim

#endif
