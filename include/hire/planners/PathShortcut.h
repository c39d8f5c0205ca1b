#ifndef HIRE_PLANNERS_PATH_SHORTCUT_H
#define HIRE_PLANNERS_PATH_SHORTCUT_H

#include <cstddef>
#include <functional>
#include <vector>

#include "hire/core/Types.h"
#include "hire/map/OccupancyMap.h"

namespace hire::planners
{
    /// Whether the straight segment from point i to a later point k may replace the points
    /// between them.
    using ShortcutTest = std::function<bool(std::size_t i, std::size_t k)>;

    /**
     * Greedy straight-line shortcuts of a path of count points whose consecutive pairs are
     * valid: from each kept point i, the farthest later point k with segmentOk(i, k), tried in
     * order i + 2, i + 3, ... and stopping at the first failure, is kept next (the next point
     * when none passes). Returns the kept indices, 0 and count - 1 included (empty for no
     * point). Like OMPL's PathSimplifier::reduceVertices, but deterministic and in one pass.
     */
    std::vector<std::size_t> shortcutPath(std::size_t count, const ShortcutTest &segmentOk);

    /**
     * shortcutPath over points where a segment a-b replacing points i..k keeps their smallest
     * clearance (keepsClearance, sampled every step) and passes segmentValid(a, b); the kept
     * points. The shortcut rule HIRE and the frontier grid share.
     */
    std::vector<Vec3> shortcutKeepingClearance(
        const std::vector<Vec3> &points, const std::function<double(const Vec3 &)> &clearanceAt,
        double step, const std::function<bool(const Vec3 &, const Vec3 &)> &segmentValid);

    /// The distance field at p, no more than cap and than p's distance to the map's bounds:
    /// beyond them the validity checker calls space unknown, and the worlds' floor lies there,
    /// which the distance field does not see.
    double clearanceInBounds(const OccupancyMap &map, const Vec3 &p, double cap);

    /// The polyline with every segment longer than maxSegment (> 0) split evenly into the fewest
    /// pieces no longer than it; the new points lie on the segments.
    std::vector<Vec3> splitLongSegments(const std::vector<Vec3> &points, double maxSegment);

    /**
     * True when the clearance of the segment a-b, sampled every step (> 0) from a to b both
     * included, stays at least wanted - step / 2: the distance field is quantised to voxels, so
     * half a voxel of slack.
     */
    bool keepsClearance(const Vec3 &a, const Vec3 &b, double wanted, double step,
                        const std::function<double(const Vec3 &)> &clearanceAt);
}  // namespace hire::planners

#endif
