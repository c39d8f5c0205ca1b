#ifndef HIRE_PLANNERS_HIRE_FRONTIER_DETECTOR_H
#define HIRE_PLANNERS_HIRE_FRONTIER_DETECTOR_H

#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>
#include <string>
#include <vector>

#include "hire/core/Types.h"
#include "hire/map/OccupancyMap.h"
#include "hire/planners/hire/FrontierRegion.h"

namespace hire::planners
{
    /**
     * Heuristic frontier detection (paper IV-A, Fig. 3): slice the voxel map at several heights,
     * turn each slice into an 8-bit image (unknown = 255 bright, free and occupied dark) and run
     * OpenCV's SimpleBlobDetector for bright blobs; each blob is a circle (F, R, h).
     *
     * The detector is configured so that the binary image is binarised exactly once (threshold
     * 127, one step, minRepeatability 1: with the default multi-threshold loop every threshold
     * would give the same binary image, at several times the cost), with no maximum area (a
     * fully unknown map is one big blob) and no circularity filter (the authors' code).
     *
     * Stateless apart from its parameters; detect() is const and thread-safe (debug images
     * aside, which overwrite the same files).
     */
    class FrontierDetector
    {
    public:
        /// Validates params (throws InvalidInput naming the bad field).
        explicit FrontierDetector(const FrontierDetectorParams &params = FrontierDetectorParams());

        const FrontierDetectorParams &params() const { return params_; }

        /// Frontier regions of all slices, ordered by slice then by the detector's order.
        std::vector<FrontierRegion> detect(const OccupancyMap &map) const;

        /// Frontier regions of the one slice at height z (m).
        std::vector<FrontierRegion> detectSlice(const OccupancyMap &map, double z) const;

        /// Heights (m) of the slices detect() cuts.
        std::vector<double> sliceHeights(const OccupancyMap &map) const;

        /// The 8-bit slice image at height z (unknown 255, free 0, occupied occupiedGrey, dark
        /// frame): the voxel layer containing z. InvalidInput if z is not finite or not inside
        /// the map's grid.
        cv::Mat sliceImage(const OccupancyMap &map, double z) const;

        /// The pixel <-> world mapping of sliceImage() for this map.
        SliceGeometry geometry(const OccupancyMap &map) const;

    private:
        /// The configured detector (see the class comment) for pixels of the given size (m).
        cv::Ptr<cv::SimpleBlobDetector> makeBlobDetector(double pixelSize) const;
        /// Runs the blob detector on a slice image and converts keypoints to regions at height z.
        std::vector<FrontierRegion> blobs(const cv::Mat &image, const SliceGeometry &g, double z,
                                          cv::SimpleBlobDetector &detector) const;
        void writeDebugImage(const cv::Mat &image, const std::vector<FrontierRegion> &regions,
                             const SliceGeometry &g, std::size_t slice) const;

        FrontierDetectorParams params_;
    };
}  // namespace hire::planners

#endif
