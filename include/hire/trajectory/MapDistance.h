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

    /**
     * d(p) limited by the planning volume: min(d(p), s(p) + boundMargin), with s(p) the signed
     * distance from p to the nearest face of bounds, positive inside (the gradient is that of
     * the smaller term). With boundMargin = the optimiser's staticHardMargin, a curve may touch
     * the bounds (where the planner's states may lie) but not leave them: outside the map the
     * distance field reads "far from everything", so without this bound a curve near the floor
     * of the planning volume (unobserved floor, or below the map) was pulled out of it and flown
     * into the ground (frontier on floorplan2_dynamic_5 at 305.7 s, down to z = -0.33 m).
     * Throws InvalidInput for an empty or non-finite box or a negative margin.
     */
    DistanceFunction boundedDistanceFunction(DistanceFunction distance, const Box3 &bounds,
                                             double boundMargin);
}  // namespace hire::trajectory

#endif
