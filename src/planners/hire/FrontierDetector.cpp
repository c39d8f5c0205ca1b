#include "hire/planners/hire/FrontierDetector.h"

#include <algorithm>
#include <array>
#include <cfloat>
#include <cmath>
#include <opencv2/features2d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace hire::planners
{
    namespace
    {
        constexpr unsigned char kUnknown = 255;  ///< bright: what the detector looks for
        constexpr unsigned char kFree = 0;
        /// The image holds dark (<= 126) and bright (255) pixels only: one binarisation at this
        /// threshold (pixels above it become the blob colour) sees every bright region.
        constexpr float kBinarizeThreshold = 127.0f;
    }  // namespace

    void FrontierDetectorParams::validate() const
    {
        if (!(sliceSpacing > 0.0 && sliceSpacing <= 10.0))
            throw InvalidInput("FrontierDetector sliceSpacing must be in (0, 10] m, got " +
                               std::to_string(sliceSpacing));
        requireInRange(sliceMargin, 0.0, 10.0, "FrontierDetector sliceMargin");
        if (downsample < 1 || downsample > 16)
            throw InvalidInput("FrontierDetector downsample must be in [1, 16], got " +
                               std::to_string(downsample));
        if (!(minBlobArea > 0.0 && minBlobArea <= 1e6))
            throw InvalidInput("FrontierDetector minBlobArea must be in (0, 1e6] m^2, got " +
                               std::to_string(minBlobArea));
        requireInRange(minConvexity, 0.0, 1.0, "FrontierDetector minConvexity");
        requireInRange(minInertiaRatio, 0.0, 1.0, "FrontierDetector minInertiaRatio");
        if (borderPixels < 0 || borderPixels > 100)
            throw InvalidInput("FrontierDetector borderPixels must be in [0, 100], got " +
                               std::to_string(borderPixels));
        if (occupiedGrey < 0 || occupiedGrey >= int(kBinarizeThreshold))
            throw InvalidInput("FrontierDetector occupiedGrey must be in [0, 126], got " +
                               std::to_string(occupiedGrey));
    }

    bool SliceGeometry::toPixel(double x, double y, int &row, int &col) const
    {
        if (!std::isfinite(x) || !std::isfinite(y) || pixelSize <= 0.0)
            return false;
        const double c = std::floor((x - originX) / pixelSize);
        const double r = double(rows) - 1.0 - std::floor((y - originY) / pixelSize);
        if (c < 0 || c >= cols || r < 0 || r >= rows)
            return false;
        row = int(r);
        col = int(c);
        return true;
    }

    FrontierDetector::FrontierDetector(const FrontierDetectorParams &params) : params_(params)
    {
        params_.validate();
    }

    SliceGeometry FrontierDetector::geometry(const OccupancyMap &map) const
    {
        const Eigen::Vector3i n = map.gridSize();
        const Vec3 corner =
            map.indexCenter(Eigen::Vector3i::Zero()) - Vec3::Constant(0.5 * map.resolution());
        SliceGeometry g;
        g.originX = corner.x();
        g.originY = corner.y();
        g.pixelSize = map.resolution() * params_.downsample;
        g.cols = (n.x() + params_.downsample - 1) / params_.downsample;
        g.rows = (n.y() + params_.downsample - 1) / params_.downsample;
        return g;
    }

    std::vector<double> FrontierDetector::sliceHeights(const OccupancyMap &map) const
    {
        const double lo = map.bounds().min().z() + params_.sliceMargin;
        const double hi = map.bounds().max().z() - params_.sliceMargin;
        std::vector<double> z;
        // A tolerance of a micrometre keeps a slice that lands on hi despite rounding.
        for (int k = 0; lo + k * params_.sliceSpacing <= hi + 1e-6; ++k)
            z.push_back(lo + k * params_.sliceSpacing);
        if (z.empty())
            z.push_back(0.5 * (map.bounds().min().z() + map.bounds().max().z()));
        return z;
    }

    cv::Mat FrontierDetector::sliceImage(const OccupancyMap &map, double z) const
    {
        if (!std::isfinite(z))
            throw InvalidInput("FrontierDetector slice height must be finite");
        Eigen::Vector3i probe;
        Vec3 p = map.indexCenter(Eigen::Vector3i::Zero());
        p.z() = z;
        if (!map.toIndex(p, probe))
            throw InvalidInput("FrontierDetector slice height " + std::to_string(z) +
                               " is outside the map grid");
        const int iz = probe.z();
        const SliceGeometry g = geometry(map);
        const Eigen::Vector3i n = map.gridSize();
        const int f = params_.downsample;
        unsigned char lut[3];
        lut[int(VoxelState::Unknown)] = kUnknown;
        lut[int(VoxelState::Free)] = kFree;
        lut[int(VoxelState::Occupied)] = (unsigned char)params_.occupiedGrey;
        cv::Mat image(g.rows, g.cols, CV_8UC1);
        // Per pixel column of the current image row: voxel counts by state (downsample > 1).
        std::vector<std::array<int, 3>> counts(f > 1 ? std::size_t(g.cols) : 0);
        for (int r = 0; r < g.rows; ++r)
        {
            unsigned char *row = image.ptr<unsigned char>(r);
            const int by = g.rows - 1 - r;  // image row 0 is the highest y
            if (f == 1)
            {
                for (int x = 0; x < n.x(); ++x)
                    row[x] = lut[int(map.stateAt(Eigen::Vector3i(x, by, iz)))];
                continue;
            }
            std::fill(counts.begin(), counts.end(), std::array<int, 3>{0, 0, 0});
            for (int y = by * f; y < std::min(n.y(), by * f + f); ++y)
                for (int c = 0; c < g.cols; ++c)
                    for (int x = c * f; x < std::min(n.x(), c * f + f); ++x)
                        ++counts[std::size_t(c)][int(map.stateAt(Eigen::Vector3i(x, y, iz)))];
            for (int c = 0; c < g.cols; ++c)
            {
                const std::array<int, 3> &k = counts[std::size_t(c)];
                const int unknown = k[int(VoxelState::Unknown)];
                row[c] = 2 * unknown > k[0] + k[1] + k[2]   ? kUnknown
                         : k[int(VoxelState::Occupied)] > 0 ? lut[int(VoxelState::Occupied)]
                                                            : kFree;
            }
        }
        const int b = params_.borderPixels;
        if (b > 0)
        {
            image.rowRange(0, std::min(b, g.rows)).setTo(0);
            image.rowRange(std::max(0, g.rows - b), g.rows).setTo(0);
            image.colRange(0, std::min(b, g.cols)).setTo(0);
            image.colRange(std::max(0, g.cols - b), g.cols).setTo(0);
        }
        return image;
    }

    cv::Ptr<cv::SimpleBlobDetector> FrontierDetector::makeBlobDetector(double pixelSize) const
    {
        cv::SimpleBlobDetector::Params p;
        p.minThreshold = kBinarizeThreshold;
        p.maxThreshold = kBinarizeThreshold + 1.0f;  // one threshold: the image is binary
        p.thresholdStep = 1.0f;
        p.minRepeatability = 1;
        p.filterByColor = true;
        p.blobColor = kUnknown;
        p.filterByArea = true;
        p.minArea = float(params_.minBlobArea / (pixelSize * pixelSize));
        p.maxArea = FLT_MAX;
        p.filterByCircularity = false;
        p.filterByInertia = params_.filterByInertia;
        p.minInertiaRatio = float(params_.minInertiaRatio);
        p.maxInertiaRatio = FLT_MAX;
        p.filterByConvexity = true;
        p.minConvexity = float(params_.minConvexity);
        p.maxConvexity = FLT_MAX;
        return cv::SimpleBlobDetector::create(p);
    }

    std::vector<FrontierRegion> FrontierDetector::blobs(const cv::Mat &image,
                                                        const SliceGeometry &g, double z,
                                                        cv::SimpleBlobDetector &detector) const
    {
        std::vector<cv::KeyPoint> keypoints;
        detector.detect(image, keypoints);
        std::vector<FrontierRegion> regions;
        regions.reserve(keypoints.size());
        for (const cv::KeyPoint &k : keypoints)
        {
            const double radius = 0.5 * double(k.size) * g.pixelSize;  // size is a diameter
            regions.push_back({g.toWorld(k.pt.x, k.pt.y, z), radius, 4.0 * radius * radius});
        }
        return regions;
    }

    std::vector<FrontierRegion> FrontierDetector::detectSlice(const OccupancyMap &map,
                                                              double z) const
    {
        const SliceGeometry g = geometry(map);
        return blobs(sliceImage(map, z), g, z, *makeBlobDetector(g.pixelSize));
    }

    std::vector<FrontierRegion> FrontierDetector::detect(const OccupancyMap &map) const
    {
        const SliceGeometry g = geometry(map);
        const std::vector<double> heights = sliceHeights(map);
        const cv::Ptr<cv::SimpleBlobDetector> detector = makeBlobDetector(g.pixelSize);
        std::vector<FrontierRegion> all;
        for (std::size_t k = 0; k < heights.size(); ++k)
        {
            const cv::Mat image = sliceImage(map, heights[k]);
            std::vector<FrontierRegion> regions = blobs(image, g, heights[k], *detector);
            if (!params_.debugDirectory.empty())
                writeDebugImage(image, regions, g, k);
            all.insert(all.end(), regions.begin(), regions.end());
        }
        return all;
    }

    void FrontierDetector::writeDebugImage(const cv::Mat &image,
                                           const std::vector<FrontierRegion> &regions,
                                           const SliceGeometry &g, std::size_t slice) const
    {
        cv::Mat colour;
        cv::cvtColor(image, colour, cv::COLOR_GRAY2BGR);
        for (const FrontierRegion &r : regions)
        {
            int row = 0, col = 0;
            if (!g.toPixel(r.center.x(), r.center.y(), row, col))
                continue;
            const int radius = std::max(1, int(std::lround(r.radius / g.pixelSize)));
            cv::circle(colour, cv::Point(col, row), radius, cv::Scalar(0, 0, 255), 1);
            cv::drawMarker(colour, cv::Point(col, row), cv::Scalar(0, 0, 255));
        }
        const std::string path =
            params_.debugDirectory + "/slice_" + std::to_string(slice) + ".png";
        bool ok = false;
        try
        {
            ok = cv::imwrite(path, colour);
        }
        catch (const cv::Exception &)
        {
            ok = false;
        }
        if (!ok)
            throw InvalidInput("FrontierDetector cannot write debug image " + path);
    }
}  // namespace hire::planners
