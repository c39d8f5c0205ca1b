// Validation of the occupancy map parameters (the OctoMap sensor model of docs/design.md,
// "Defaults and their sources").
#include <cmath>
#include <cstdio>
#include <string>

#include "hire/core/GridSize.h"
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

    }  // namespace

    double gridVoxelEstimate(const Box3 &bounds, double resolution)
    {
        const Eigen::Array3d cells =
            ((bounds.max() - bounds.min()) / resolution).array().max(0.0) + kPartialVoxels;
        return cells.prod();
    }

    void requireGridWithin(const Box3 &bounds, double resolution, std::size_t maxVoxels,
                           const std::string &what, const std::string &limitName)
    {
        const double n = gridVoxelEstimate(bounds, resolution);
        if (n <= double(maxVoxels))
            return;
        const Vec3 extent = bounds.max() - bounds.min();
        char text[256];
        std::snprintf(text, sizeof text,
                      "%s: bounds of %.1f x %.1f x %.1f m at resolution %g m need about %.3g "
                      "voxels, more than the limit of %zu (%s raises it; the map needs about "
                      "25 bytes a voxel)",
                      what.c_str(), extent.x(), extent.y(), extent.z(), resolution, n, maxVoxels,
                      limitName.c_str());
        throw InvalidInput(text);
    }

    const ParamTable<SensorModel> &SensorModel::table()
    {
        using S = SensorModel;
        static const ParamTable<S> t =
            ParamTable<S>()
                .real("prob_hit", &S::probHit, ParamRange::open(0.5, 1.0), "SensorModel::probHit",
                      "P(occupied | hit) of OctoMap's sensor model")
                .real("prob_miss", &S::probMiss, ParamRange::open(0.0, 0.5),
                      "SensorModel::probMiss", "P(occupied | pass-through)")
                .real("clamp_min", &S::clampMin, ParamRange::open(0.0, 0.5),
                      "SensorModel::clampMin", "lower clamping probability")
                .real("clamp_max", &S::clampMax, ParamRange::open(0.5, 1.0),
                      "SensorModel::clampMax", "upper clamping probability")
                .real("occupancy_threshold", &S::occupancyThreshold, ParamRange::open(0.5, 1.0),
                      "SensorModel::occupancyThreshold",
                      "a voxel is occupied above this probability (below clamp_max)")
                .real("grazing_incidence_deg", &S::grazingIncidenceDeg, ParamRange::closed(0, 90),
                      "SensorModel::grazingIncidenceDeg",
                      "a depth ray meeting its surface more obliquely (deg from the normal) frees "
                      "no occupied voxel; 90: every ray does, as OctoMap");
        return t;
    }

    void SensorModel::validate() const
    {
        table().check(*this);
        // A voxel clamped at clampMax must read as occupied, or setBox(Occupied) and loaded
        // occupied voxels would not be occupied.
        if (!(occupancyThreshold < clampMax))
            throw InvalidInput(
                "SensorModel::occupancyThreshold (" + std::to_string(occupancyThreshold) +
                ") must be below SensorModel::clampMax (" + std::to_string(clampMax) + ")");
    }

    const ParamTable<MapParams> &MapParams::table()
    {
        using M = MapParams;
        static const ParamTable<M> t =
            ParamTable<M>()
                .real("resolution", &M::resolution, ParamRange::openClosed(0.0, 10.0),
                      "MapParams::resolution", "voxel edge (m)")
                .flag("distance_field", &M::distanceField, "MapParams::distanceField",
                      "maintain the Euclidean distance field (dynamicEDT3D)")
                .real("max_distance", &M::maxDistance, ParamRange::openClosed(0.0, 20.0),
                      "MapParams::maxDistance", "distance field saturation (m)")
                .flag("unknown_as_occupied_in_distance", &M::unknownAsOccupiedInDistance,
                      "MapParams::unknownAsOccupiedInDistance",
                      "the distance field treats unknown voxels as obstacles")
                .flag("map_beyond_bounds", &M::mapBeyondBounds, "MapParams::mapBeyondBounds",
                      "insertion also maps voxels beyond the bounds (as OctoMap does)")
                .integer("max_grid_voxels", &M::maxGridVoxels,
                         ParamRange::closed(1, double(kGridVoxelLimit)), "MapParams::maxGridVoxels",
                         "largest dense grid (voxels in the bounds) of the map and the ground "
                         "truth; about 25 bytes per voxel; a larger world is refused at the start");
        return t;
    }

    void MapParams::validate() const
    {
        table().check(*this);
        sensor.validate();
        if (!bounds.min().allFinite() || !bounds.max().allFinite())
            throw InvalidInput("MapParams::bounds must be finite (got NaN or infinity)");
        if (!(bounds.min().array() < bounds.max().array()).all())
            throw InvalidInput(
                "MapParams::bounds must be a non-empty box (min < max on every axis)");
        const double limit = kOctreeHalfCells * resolution;
        if (!((bounds.min().array() >= -limit).all() && (bounds.max().array() <= limit).all()))
            throw InvalidInput("MapParams::bounds must lie within +/-" + std::to_string(limit) +
                               " m, the octree's reach at this resolution");
        requireGridWithin(bounds, resolution, maxGridVoxels, "MapParams::bounds",
                          "MapParams::maxGridVoxels");
    }
}  // namespace hire
