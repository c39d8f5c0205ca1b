#ifndef HIRE_TRAJECTORY_BOX_SWEEP_H
#define HIRE_TRAJECTORY_BOX_SWEEP_H

#include <optional>

#include "hire/map/OccupancyMap.h"
#include "hire/trajectory/Trajectory.h"

namespace hire::trajectory
{
    /**
     * The robot box swept along a trajectory against the map (paper Sec. IV-D: the remaining
     * trajectory is checked against the updated map). The optimiser's hard check keeps the curve
     * staticHardMargin from the nearest occupied voxel, a sphere inside the robot box: past a
     * wall's end a curve can keep that distance while the box's corner (0.35 m from its centre
     * for 0.5 x 0.5 m) cuts the wall. This check is the box itself.
     *
     * Returns the first local time tau in [from, duration()] (steps of `step`, and the end) at
     * which the axis-aligned box of half extents `half` at the trajectory's position overlaps a
     * voxel the map knows occupied (none when from > duration(); unknown voxels pass: a smoothed
     * corner may graze unknown cells of a path the planner kept in known free space), or nothing.
     * Positions within startExempt of the trajectory's start are skipped (where the robot stood
     * when it set off: a contact being left, not a new obstacle). Throws InvalidInput for an empty
     * trajectory, a non-finite or negative `from`, `step` <= 0, a negative half extent or
     * startExempt.
     */
    std::optional<double> firstBoxContact(const Trajectory &trajectory, const OccupancyMap &map,
                                          const Vec3 &half, double from, double step,
                                          double startExempt);
}  // namespace hire::trajectory

#endif
