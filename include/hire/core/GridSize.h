#ifndef HIRE_CORE_GRID_SIZE_H
#define HIRE_CORE_GRID_SIZE_H

#include <cstddef>
#include <string>

#include "hire/core/Types.h"

namespace hire
{
    /// Voxels of a dense grid of edge resolution over bounds, with a partial voxel at both ends
    /// of every axis: an upper bound of what any grid over the bounds holds (the map's state
    /// mirror and distance field, the ground truth's bit sets).
    double gridVoxelEstimate(const Box3 &bounds, double resolution);

    /// Throws InvalidInput unless gridVoxelEstimate(bounds, resolution) <= maxVoxels. Called
    /// before a grid is allocated, so that a world too large for memory is refused at once and
    /// not by bad_alloc after minutes; the message names what (whose bounds) and limitName, the
    /// parameter that raises the limit.
    void requireGridWithin(const Box3 &bounds, double resolution, std::size_t maxVoxels,
                           const std::string &what, const std::string &limitName);
}  // namespace hire

#endif
