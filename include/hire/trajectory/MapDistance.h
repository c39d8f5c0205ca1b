#ifndef HIRE_TRAJECTORY_MAP_DISTANCE_H
#define HIRE_TRAJECTORY_MAP_DISTANCE_H

#include "hire/map/OccupancyMap.h"
#include "hire/trajectory/TrajectoryOptimizer.h"

namespace hire::trajectory
{
    /**
     * The static clearance of TrajectoryProblem::distance bound to an OccupancyMap's Euclidean
     * distance field. OccupancyMap::distance is constant over each voxel, which gives L-BFGS's
     * line search a staircase; this function interpolates it trilinearly between the 8
     * surrounding voxel centres (OctoMap centres sit at (k + 1/2) * resolution) and returns the
     * exact gradient of that continuous interpolant. The field measures centre-to-centre
     * distance, so half a voxel is subtracted to approximate the clearance from the occupied
     * voxel's face (conservative). The map must outlive the function.
     */
    DistanceFunction mapDistanceFunction(const OccupancyMap &map);
}  // namespace hire::trajectory

#endif
