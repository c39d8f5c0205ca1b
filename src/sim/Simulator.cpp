#include "hire/sim/Simulator.h"

#include <algorithm>
#include <cmath>

#include "hire/sim/StaticScene.h"

namespace hire::sim
{
    const ParamTable<SimulatorParams> &SimulatorParams::table()
    {
        using P = SimulatorParams;
        static const ParamTable<P> t = ParamTable<P>().real(
            "dt", &P::dt, ParamRange::openClosed(0, 0.1), "simulator dt", "physics step (s)");
        return t;
    }

    void SimulatorParams::validate() const
    {
        table().check(*this);
        camera.validate();
        detector.validate();
        uav.validate();
        monitor.validate();
        requireFinite(robotHalfExtents, "simulator robotHalfExtents");
        if (!(robotHalfExtents.array() > 0.0).all() || !(robotHalfExtents.array() <= 5.0).all())
            throw InvalidInput("simulator robotHalfExtents must each be in (0, 5] m");
    }

    Simulator::Simulator(World world, const SimulatorParams &params)
        : params_((params.validate(), params)),
          world_(std::move(world)),
          camera_(params.camera),
          detector_(params.detector),
          uav_(params.uav),
          monitor_(params.monitor)
    {
        world_.prepare();
        uav_.reset(world_.start, world_.startYaw);
        monitor_.check(world_, 0.0, uav_.position(), params_.robotHalfExtents);
    }

    void Simulator::step(const ReferenceState &ref)
    {
        uav_.step(params_.dt, ref);
        ++steps_;
        monitor_.check(world_, time(), uav_.position(), params_.robotHalfExtents, uav_.velocity());
    }

    bool Simulator::cameraDue() const
    {
        // Half a physics step of tolerance so that a frame every 1 / rateHz lands on a step.
        return time() + 0.5 * params_.dt >= double(frames_) / params_.camera.rateHz;
    }

    DepthImage Simulator::renderDepth()
    {
        DepthImage image = camera_.render(world_, time(), uav_.pose());
        // The next frame is due one period after this one's slot (no burst after a pause).
        const long slot = long(std::floor((time() + 0.5 * params_.dt) * params_.camera.rateHz));
        frames_ = std::max(frames_ + 1, slot + 1);
        return image;
    }

    DynamicObstacles Simulator::detectPeople()
    {
        return detector_.detect(world_, time(), uav_.pose());
    }
}  // namespace hire::sim
