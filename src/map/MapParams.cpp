// Validation of the occupancy map parameters (DESIGN.md §4 defaults, OctoMap sensor model).
#include <cmath>
#include <string>

#include "hire/map/OccupancyMap.h"

namespace hire
{
    namespace
    {
        /// OctoMap keys are 16 bit: cells -2^15 .. 2^15 - 1 around the origin per axis.
        constexpr double kOctreeHalfCells = 32768.0;
        /// Voxels an axis may gain beyond extent / resolution: a partial voxel at each end.
        constexpr double kPartialVoxels = 2.0;
        /// Largest accepted MapParams::maxGridVoxels.
        constexpr std::size_t kGridVoxelLimit = std::size_t(1) << 31;

        /// Throws InvalidInput("<what> must be in (lo, hi)") unless lo < value < hi.
        void requireOpen(double value, double lo, double hi, const std::string &what)
        {
            if (!(value > lo && value < hi))
                throw InvalidInput(what + " must be in (" + std::to_string(lo) + ", " +
                                   std::to_string(hi) + "), got " + std::to_string(value));
        }

        /// Throws InvalidInput("<what> must be in (lo, hi]") unless lo < value <= hi.
        void requireHalfOpen(double value, double lo, double hi, const std::string &what)
        {
            if (!(value > lo && value <= hi))
                throw InvalidInput(what + " must be in (" + std::to_string(lo) + ", " +
                                   std::to_string(hi) + "], got " + std::to_string(value));
        }
    }  // namespace

    void SensorModel::validate() const
    {
        requireOpen(probHit, 0.5, 1.0, "SensorModel::probHit");
        requireOpen(probMiss, 0.0, 0.5, "SensorModel::probMiss");
        requireOpen(clampMin, 0.0, 0.5, "SensorModel::clampMin");
        requireOpen(clampMax, 0.5, 1.0, "SensorModel::clampMax");
        requireOpen(occupancyThreshold, 0.5, 1.0, "SensorModel::occupancyThreshold");
        // A voxel clamped at clampMax must read as occupied, or setBox(Occupied) and loaded
        // occupied voxels would not be occupied.
        if (!(occupancyThreshold < clampMax))
            throw InvalidInput(
                "SensorModel::occupancyThreshold (" + std::to_string(occupancyThreshold) +
                ") must be below SensorModel::clampMax (" + std::to_string(clampMax) + ")");
    }

    void MapParams::validate() const
    {
        requireHalfOpen(resolution, 0.0, 10.0, "MapParams::resolution");
        sensor.validate();
        requireHalfOpen(maxDistance, 0.0, 20.0, "MapParams::maxDistance");
        if (!(maxGridVoxels >= 1 && maxGridVoxels <= kGridVoxelLimit))
            throw InvalidInput("MapParams::maxGridVoxels must be in [1, 2^31], got " +
                               std::to_string(maxGridVoxels));
        if (!bounds.min().allFinite() || !bounds.max().allFinite())
            throw InvalidInput("MapParams::bounds must be finite (got NaN or infinity)");
        if (!(bounds.min().array() < bounds.max().array()).all())
            throw InvalidInput(
                "MapParams::bounds must be a non-empty box (min < max on every axis)");
        const double limit = kOctreeHalfCells * resolution;
        if (!((bounds.min().array() >= -limit).all() && (bounds.max().array() <= limit).all()))
            throw InvalidInput("MapParams::bounds must lie within +/-" + std::to_string(limit) +
                               " m, the octree's reach at this resolution");
        const Eigen::Array3d cells =
            ((bounds.max() - bounds.min()) / resolution).array() + kPartialVoxels;
        if (cells.prod() > double(maxGridVoxels))
            throw InvalidInput("MapParams::bounds cover about " + std::to_string(cells.prod()) +
                               " voxels, more than MapParams::maxGridVoxels (" +
                               std::to_string(maxGridVoxels) + ")");
    }
}  // namespace hire
