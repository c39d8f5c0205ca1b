// The partly explored maps of the frontier benchmark (benchmarks/planners_frontier.cpp), shared
// with the detector's identity test: a 40 x 5 x 2.5 m corridor and a 40 x 40 x 2.5 m maze, both
// at 0.1 m, explored by inserting the simulator's depth images along a short flight.
#ifndef HIRE_BENCHMARKS_FRONTIER_BENCH_MAPS_H
#define HIRE_BENCHMARKS_FRONTIER_BENCH_MAPS_H

#include <cmath>
#include <memory>
#include <utility>
#include <vector>

#include "hire/map/OccupancyMap.h"
#include "hire/sim/DepthCamera.h"
#include "hire/sim/ProceduralWorlds.h"

namespace hire::bench
{
    /// A map of world explored by depth images from the given (position, yaw) views.
    inline std::unique_ptr<OccupancyMap> explore(const sim::World &world,
                                                 const std::vector<std::pair<Vec3, double>> &views)
    {
        MapParams p;
        p.bounds = world.bounds;
        p.distanceField = false;
        auto map = std::make_unique<OccupancyMap>(p);
        sim::DepthCamera camera;
        for (const auto &[position, yaw] : views)
        {
            const Eigen::Isometry3d body =
                Eigen::Translation3d(position) * Eigen::AngleAxisd(yaw, Vec3::UnitZ());
            const DepthImage image = camera.render(world, 0.0, body);
            map->insertDepthImage(image, camera.intrinsics(), body * opticalToBody(), 0.05,
                                  camera.params().range);
        }
        return map;
    }

    /// Corridor explored for its first 12 m (views every metre, looking ahead and to the sides).
    inline std::unique_ptr<OccupancyMap> exploredCorridor()
    {
        const sim::World world = sim::makeCorridorWorld({}, 1);
        std::vector<std::pair<Vec3, double>> views;
        for (double x = 0.0; x <= 12.0; x += 1.0)
            for (double yaw : {-0.8, 0.0, 0.8})
                views.push_back({world.start + Vec3(x, 0, 0), yaw});
        return explore(world, views);
    }

    /// 40 x 40 m maze explored around its start (a full turn at nine points 2 m apart).
    inline std::unique_ptr<OccupancyMap> exploredMaze()
    {
        const sim::World world = sim::makeMazeWorld({}, 1);
        std::vector<std::pair<Vec3, double>> views;
        for (double dx : {0.0, 2.0, 4.0})
            for (double dy : {0.0, 2.0, 4.0})
                for (int k = 0; k < 8; ++k)
                    views.push_back({world.start + Vec3(dx, dy, 0), k * M_PI / 4});
        return explore(world, views);
    }
}  // namespace hire::bench

#endif
