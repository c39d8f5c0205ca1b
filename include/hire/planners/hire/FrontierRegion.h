#ifndef HIRE_PLANNERS_HIRE_FRONTIER_REGION_H
#define HIRE_PLANNERS_HIRE_FRONTIER_REGION_H

// What the frontier detector (FrontierDetector.h) finds and how it is tuned, without OpenCV:
// the planner and the sampler hold these.

#include <string>

#include "hire/core/Types.h"

namespace hire::planners
{
    /// A heuristic frontier F_i = C_i(F_i, R_i, h_i) of paper IV-A, eq. 1: a circle of centre
    /// (x, y) and radius R at slice height h, mainly containing unexplored space.
    struct FrontierRegion
    {
        Vec3 center;    ///< x, y of the blob centre and z = h, the slice height (m)
        double radius;  ///< R (m): half the blob diameter reported by the detector
        /// Sampling weight, proportional to the blob size squared (the authors' code): (2 R)^2 in
        /// m^2.
        double weight;
    };

    /// Tunables of the frontier detector (the authors' defaults where they gave them).
    struct FrontierDetectorParams
    {
        /// Vertical distance between slices (m), range (0, 10]; the authors': 0.3 m.
        double sliceSpacing{0.3};
        /// Slices are cut at bounds.min.z + sliceMargin + k * sliceSpacing while at most
        /// bounds.max.z - sliceMargin (m), range [0, 10]. Default half a spacing, so the slices
        /// sit in the middle of equal bands (0.15, 0.45, ... 2.25 m in a 2.5 m tall map). When
        /// the margins leave no room, one slice is cut at mid height.
        double sliceMargin{0.15};
        /// Voxels per pixel side, range [1, 16]; a pixel is unknown when more than half of the
        /// grid voxels it covers are. Default 1 (one pixel per voxel, as the authors).
        int downsample{1};
        /// Smallest blob area (m^2), range (0, 1e6]; converted to pixels with the map resolution
        /// and downsample (the authors': 1 m^2, 100 px at 0.1 m). OpenCV measures the area
        /// enclosed by the contour through the boundary pixel centres, so a square of s x s
        /// pixels has area (s - 1)^2.
        double minBlobArea{1.0};
        /// Smallest blob convexity (area / convex hull area), range [0, 1]; the authors': 0.1.
        double minConvexity{0.1};
        /// Inertia filter (elongation), off by default: a long unexplored corridor ahead is one
        /// elongated blob and must be kept (the authors' value 0.1 would drop a 5 x 40 m strip).
        bool filterByInertia{false};
        double minInertiaRatio{0.1};  ///< range [0, 1], used when filterByInertia
        /// Width (pixels) of the dark frame drawn around each slice image, range [0, 100], so
        /// blobs touching the map edge get a closed contour. The authors' frame swapped width and
        /// height; here it follows the image's own rows and cols (tested on non-square maps).
        int borderPixels{1};
        /// Grey level of occupied pixels, range [0, 126] (free is 0, unknown 255). The image is
        /// binarised once at 127, so any value here is dark for the detector; a non-zero value
        /// only makes the debug images readable.
        int occupiedGrey{0};
        /// When not empty, detect() writes slice_<k>.png (blobs drawn in red) into this existing
        /// directory; InvalidInput if a file cannot be written.
        std::string debugDirectory;
        /// Throws InvalidInput naming the first bad field.
        void validate() const;
    };

    /// Pixel <-> world mapping of the slice images of a map (exact, for any map shape). Column
    /// c covers grid voxels x in [c f, c f + f), row r covers grid voxels y in
    /// [(rows - 1 - r) f, (rows - r) f) with f = downsample: row 0 is the top of the image, the
    /// highest y (north up, x to the right). In OpenCV's sub-pixel convention (pixel centres at
    /// integer coordinates, u = column, v = row):
    ///   x = originX + (u + 0.5) * pixelSize,   y = originY + (rows - v - 0.5) * pixelSize,
    /// where (originX, originY) is the min corner of the map's dense grid.
    struct SliceGeometry
    {
        double originX{0}, originY{0};  ///< min corner of the dense grid (m)
        double pixelSize{0};            ///< resolution * downsample (m)
        int rows{0}, cols{0};
        Vec3 toWorld(double u, double v, double z) const
        {
            return Vec3(originX + (u + 0.5) * pixelSize, originY + (rows - v - 0.5) * pixelSize, z);
        }
        /// Pixel (row, col) containing (x, y); false when outside the image.
        bool toPixel(double x, double y, int &row, int &col) const;
    };
}  // namespace hire::planners

#endif
