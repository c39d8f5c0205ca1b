#ifndef HIRE_PLANNERS_HIRE_INFORMATION_GAIN_TABLE_H
#define HIRE_PLANNERS_HIRE_INFORMATION_GAIN_TABLE_H

// Private to InformationGain: the precomputed view table of evaluate() (see InformationGain.h).

#include <cstdint>
#include <vector>

#include "hire/planners/hire/InformationGain.h"

namespace hire::planners::detail
{
    /// Largest range / resolution (voxels) a table is built for: offsets are stored in 8 bits
    /// (the table then holds about 4 M entries, 50 MB).
    constexpr double kMaxRangeVoxels = 126.0;
    /// Upper end of InformationGainParams::yawBins (sizes evaluate()'s local counters).
    constexpr int kMaxYawBins = 4096;

    /// ViewEntry::flags: the voxel lies on its cell's ray (it occludes what follows in the cell).
    constexpr std::uint8_t kRayVoxel = 1;
    /// ViewEntry::flags: the first ray voxel of a cell; its end closes the cell's subtree.
    constexpr std::uint8_t kCellStart = 2;
    /// Deepest nesting of cells a table holds (buildViewTable checks it): sizes the walk's stack.
    constexpr int kMaxCellDepth = 48;

    /// One voxel read of evaluate(), in visiting order (camera voxel excluded); 12 bytes.
    struct ViewEntry
    {
        std::int8_t dx, dy, dz;  ///< offset from the camera voxel
        std::uint8_t flags;      ///< kRayVoxel, kCellStart
        std::uint16_t first;     ///< first yaw bin that sees the voxel
        std::uint16_t count;     ///< number of consecutive bins (circular) that see it; 0: none
        std::int32_t end;        ///< where to continue when the voxel is occupied (its shadow ends)
    };

    /**
     * The view table for a camera at the centre of a voxel of the given size (InformationGain's
     * class comment): the azimuth x elevation cells of the view partition in pre-order, each as
     * the voxels its central ray crosses (these occlude: end = past the cell and its sub-cells)
     * merged by distance with the voxels it owns (these count: first, count = their yaw bins).
     * params must be valid and range / resolution <= kMaxRangeVoxels.
     */
    std::vector<ViewEntry> buildViewTable(const InformationGainParams &params, double resolution);
}  // namespace hire::planners::detail

#endif
