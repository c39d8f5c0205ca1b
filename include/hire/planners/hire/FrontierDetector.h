#ifndef HIRE_PLANNERS_HIRE_FRONTIER_DETECTOR_H
#define HIRE_PLANNERS_HIRE_FRONTIER_DETECTOR_H

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "hire/core/Types.h"
#include "hire/map/OccupancyMap.h"
#include "hire/planners/hire/FrontierRegion.h"

namespace hire::planners
{
    /**
     * Heuristic frontier detection (paper IV-A, Fig. 3): slice the voxel map at several heights,
     * turn each slice into an 8-bit image (unknown = 255 bright, free and occupied dark) and find
     * the bright blobs as OpenCV's SimpleBlobDetector does; each blob is a circle (F, R, h).
     *
     * The regions are, bit for bit and in order, the keypoints of OpenCV's SimpleBlobDetector
     * configured to binarise the image once (threshold 127, one step, minRepeatability 1: more
     * thresholds would all give the same binary image), with no maximum area (a fully unknown
     * map is one big blob) and no circularity filter (the authors' code). The detector's steps
     * run here directly on a binary slice image, without its threshold pass and its per-call
     * overhead: cv::findContours, then per contour the area, inertia and convexity filters, the
     * centre, its colour and the median radius. tests/planners/test_frontier_identity.cpp holds
     * the two to the same output.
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
        /// Buffers reused across the contours and slices of one detect() call.
        struct BlobScratch
        {
            std::vector<std::vector<cv::Point>> contours;
            std::vector<double> distances;
            std::vector<int> rowMin, rowMax;
            std::vector<cv::Point> points, hull;
        };
        /// sliceImage() with occupied pixels at the given grey, into image (reallocated only
        /// when its size or type differs); grey 0 gives the binary image the blobs come from.
        void fillSlice(const OccupancyMap &map, double z, unsigned char occupied,
                       cv::Mat &image) const;
        /// The blobs of a binary slice image (0 and 255 only) as regions at height z.
        std::vector<FrontierRegion> blobs(const cv::Mat &binary, const SliceGeometry &g, double z,
                                          BlobScratch &scratch) const;
        /// contourArea(convexHull(contour)), exactly, in time linear in the contour's points.
        static double convexHullArea(const std::vector<cv::Point> &contour, BlobScratch &scratch);
        void writeDebugImage(const cv::Mat &image, const std::vector<FrontierRegion> &regions,
                             const SliceGeometry &g, std::size_t slice) const;

        FrontierDetectorParams params_;
    };
}  // namespace hire::planners

#endif
