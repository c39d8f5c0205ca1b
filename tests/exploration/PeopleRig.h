// The exploration loop wired to the simulator for the dynamic module's tests (test_explorer_people,
// test_explorer_overfly): small walled worlds, people, and a rig that runs Explorer as
// src/episode/Episode.cpp does.
#ifndef HIRE_TESTS_EXPLORATION_PEOPLE_RIG_H
#define HIRE_TESTS_EXPLORATION_PEOPLE_RIG_H

#include <ompl/base/SpaceInformation.h>
#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "hire/exploration/Explorer.h"
#include "hire/planners/PlannerFactory.h"
#include "hire/sim/Simulator.h"
#include "hire/spaces/PositionYawStateSpace.h"
#include "hire/validity/OctomapValidity.h"

namespace hire::test
{
    using exploration::ExplorerParams;

    inline sim::OrientedBox solid(const std::string &name, const Vec3 &min, const Vec3 &max)
    {
        sim::OrientedBox b;
        b.name = name;
        b.center = 0.5 * (min + max);
        b.size = max - min;
        return b;
    }

    /// A walled box world [0, x] x [0, y] x [0, z] with 0.15 m walls (no ceiling unless asked).
    inline sim::World walledWorld(const std::string &name, const Vec3 &size, double ceiling = -1.0)
    {
        sim::World w;
        w.name = name;
        w.bounds = Box3(Vec3::Zero(), size);
        const double t = 0.15, h = size.z();
        w.boxes.push_back(solid("south", Vec3(0, 0, 0), Vec3(size.x(), t, h)));
        w.boxes.push_back(solid("north", Vec3(0, size.y() - t, 0), Vec3(size.x(), size.y(), h)));
        w.boxes.push_back(solid("west", Vec3(0, 0, 0), Vec3(t, size.y(), h)));
        w.boxes.push_back(solid("east", Vec3(size.x() - t, 0, 0), Vec3(size.x(), size.y(), h)));
        if (ceiling > 0.0)
            w.boxes.push_back(solid("ceiling", Vec3(0, 0, ceiling), Vec3(size.x(), size.y(), h)));
        return w;
    }

    inline sim::Person standing(const Vec3 &ground, const Vec3 &size = Vec3(0.5, 0.5, 1.8))
    {
        sim::Person p;
        p.name = "standing";
        p.waypoints = {ground};
        p.speed = 0.0;
        p.size = size;
        return p;
    }

    /// A person walking from a to b and back at speed (m/s).
    inline sim::Person walking(const std::string &name, const Vec3 &a, const Vec3 &b, double speed)
    {
        sim::Person p;
        p.name = name;
        p.waypoints = {a, b};
        p.speed = speed;
        return p;
    }

    /// Marks the ground truth of `world` inside `region` as known in the map: free where the
    /// world is free, occupied where it is solid (the floor included). Models space that was
    /// observed before a person stepped into it.
    inline void markKnown(OccupancyMap &map, const sim::World &world, const Box3 &region)
    {
        map.setBox(region, VoxelState::Free);
        Box3 floor = region;
        floor.max().z() = std::min(region.max().z(), map.resolution());
        map.setBox(floor, VoxelState::Occupied);
        for (const sim::OrientedBox &b : world.boxes)  // axis-aligned here
        {
            const Box3 solid =
                Box3(b.center - 0.5 * b.size, b.center + 0.5 * b.size).intersection(region);
            if (!solid.isEmpty())
                map.setBox(solid, VoxelState::Occupied);
        }
    }

    /// Occupied voxels whose centre lies in the box.
    inline int occupiedIn(const OccupancyMap &map, const Box3 &box)
    {
        const double r = map.resolution();
        int n = 0;
        for (double x = (std::floor(box.min().x() / r) + 0.5) * r; x <= box.max().x(); x += r)
            for (double y = (std::floor(box.min().y() / r) + 0.5) * r; y <= box.max().y(); y += r)
                for (double z = (std::floor(box.min().z() / r) + 0.5) * r; z <= box.max().z();
                     z += r)
                    if (box.contains(Vec3(x, y, z)) &&
                        map.state(Vec3(x, y, z)) == VoxelState::Occupied)
                        ++n;
        return n;
    }

    /// The exploration loop wired to the simulator exactly as src/episode/Episode.cpp does it.
    struct Rig
    {
        sim::World world;
        std::shared_ptr<OccupancyMap> map;
        ompl::base::SpaceInformationPtr si;
        std::unique_ptr<exploration::Explorer> explorer;
        std::unique_ptr<sim::Simulator> sim;
        bool feedPeople{true};  ///< hand the detections to the explorer (setPeople)
        bool sawPeople{false};  ///< the detector reported someone at least once
        ReferenceState ref;
        double nextControl{0.0};
        static constexpr double kControlPeriod = 0.05;

        Rig(sim::World w, const ExplorerParams &params,
            const std::function<void(OccupancyMap &, const sim::World &)> &prefill = nullptr,
            const validity::CollisionBox &box = validity::CollisionBox(),
            const std::vector<std::pair<std::string, std::string>> &plannerParams = {})
            : world(std::move(w))
        {
            MapParams mp;
            mp.bounds = world.bounds;
            map = std::make_shared<OccupancyMap>(mp);
            if (prefill)
                prefill(*map, world);
            auto space = std::make_shared<spaces::PositionYawStateSpace>(world.bounds);
            si = std::make_shared<ompl::base::SpaceInformation>(space);
            validity::installOctomapValidity(si, map, box, UnknownPolicy::Occupied);
            si->setup();
            auto planner = planners::makeExplorationPlanner("hire", si, map, 1);
            for (const auto &[key, value] : plannerParams)
                if (!planner->params().setParam(key, value))
                    throw std::invalid_argument("planner parameter " + key + "=" + value);
            explorer = std::make_unique<exploration::Explorer>(map, si, planner, params);
            sim::SimulatorParams sp;
            sp.robotHalfExtents = validity::CollisionBox().halfExtents();
            sim = std::make_unique<sim::Simulator>(world, sp);
            ref.position = sim->uav().position();
            ref.yaw = sim->uav().yaw();
        }

        /// Runs the loop until simulated time `until`; onReference sees every reference handed
        /// out by Explorer::update.
        void run(double until,
                 const std::function<void(double, const ReferenceState &)> &onReference = nullptr)
        {
            while (sim->time() < until)
            {
                const double t = sim->time();
                if (sim->cameraDue())
                {
                    const DepthImage depth = sim->renderDepth();
                    const DynamicObstacles people = sim->detectPeople();
                    sawPeople = sawPeople || !people.empty();
                    if (feedPeople)
                        explorer->setPeople(people, t);
                    explorer->integrateDepth(depth, sim->camera().intrinsics(), sim->pose(), t);
                }
                if (t >= nextControl - 1e-9)
                {
                    nextControl += kControlPeriod;
                    const auto &uav = sim->uav();
                    ref = explorer->update(t, uav.position(), uav.velocity(), uav.yaw());
                    if (onReference)
                        onReference(t, ref);
                }
                sim->step(ref);
            }
        }
    };
}  // namespace hire::test

#endif
