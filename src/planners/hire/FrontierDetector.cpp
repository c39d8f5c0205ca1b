#include "hire/planners/hire/FrontierDetector.h"

#include <algorithm>
#include <cfloat>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstdlib>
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

        /// Twice the signed area of the closed polygon through the points (shoelace formula),
        /// exact in integers.
        std::int64_t twiceSignedArea(const std::vector<cv::Point> &polygon)
        {
            std::int64_t a = 0;
            cv::Point prev = polygon.empty() ? cv::Point() : polygon.back();
            for (const cv::Point &p : polygon)
            {
                a += std::int64_t(prev.x) * p.y - std::int64_t(prev.y) * p.x;
                prev = p;
            }
            return a;
        }

        /// z-component of (a - o) x (b - o): > 0 when o, a, b turn counter-clockwise (y up).
        std::int64_t cross(const cv::Point &o, const cv::Point &a, const cv::Point &b)
        {
            return std::int64_t(a.x - o.x) * (b.y - o.y) - std::int64_t(a.y - o.y) * (b.x - o.x);
        }
    }  // namespace

    double FrontierDetector::convexHullArea(const std::vector<cv::Point> &contour,
                                            BlobScratch &scratch)
    {
        // The hull of the contour is the hull of each row's leftmost and rightmost point, and
        // those come out sorted by (y, x) from a pass over rows (a contour is 8-connected, so it
        // meets every row between its lowest and highest): a monotone chain on them needs no
        // sort, where cv::convexHull sorts all points. Integer vertices make the shoelace sum
        // exact for any vertex order and collinear points, so the value equals
        // contourArea(convexHull(contour)) bit for bit.
        int yMin = contour.front().y, yMax = yMin;
        for (const cv::Point &p : contour)
        {
            yMin = std::min(yMin, p.y);
            yMax = std::max(yMax, p.y);
        }
        const std::size_t rows = std::size_t(yMax - yMin + 1);
        scratch.rowMin.assign(rows, INT_MAX);
        scratch.rowMax.assign(rows, INT_MIN);
        for (const cv::Point &p : contour)
        {
            const std::size_t r = std::size_t(p.y - yMin);
            scratch.rowMin[r] = std::min(scratch.rowMin[r], p.x);
            scratch.rowMax[r] = std::max(scratch.rowMax[r], p.x);
        }
        std::vector<cv::Point> &sorted = scratch.points;
        sorted.clear();
        for (std::size_t r = 0; r < rows; ++r)
        {
            if (scratch.rowMin[r] == INT_MAX)
                continue;  // not for contours, which are connected; for any point set
            sorted.emplace_back(scratch.rowMin[r], yMin + int(r));
            if (scratch.rowMax[r] != scratch.rowMin[r])
                sorted.emplace_back(scratch.rowMax[r], yMin + int(r));
        }
        // Andrew's monotone chain: one side going up the rows, the other coming back down.
        std::vector<cv::Point> &hull = scratch.hull;
        hull.clear();
        for (const cv::Point &p : sorted)
        {
            while (hull.size() >= 2 && cross(hull[hull.size() - 2], hull.back(), p) <= 0)
                hull.pop_back();
            hull.push_back(p);
        }
        const std::size_t firstSide = hull.size() + 1;
        for (std::size_t i = sorted.size() - 1; i-- > 0;)
        {
            while (hull.size() >= firstSide &&
                   cross(hull[hull.size() - 2], hull.back(), sorted[i]) <= 0)
                hull.pop_back();
            hull.push_back(sorted[i]);
        }
        hull.pop_back();  // the first point again
        return 0.5 * double(std::llabs(twiceSignedArea(hull)));
    }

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
        cv::Mat image;
        fillSlice(map, z, (unsigned char)params_.occupiedGrey, image);
        return image;
    }

    void FrontierDetector::fillSlice(const OccupancyMap &map, double z, unsigned char occupied,
                                     cv::Mat &image) const
    {
        if (!std::isfinite(z))
            throw InvalidInput("FrontierDetector slice height must be finite");
        Eigen::Vector3i probe;
        Vec3 p = map.indexCenter(Eigen::Vector3i::Zero());
        p.z() = z;
        if (!map.toIndex(p, probe))
            throw InvalidInput("FrontierDetector slice height " + std::to_string(z) +
                               " is outside the map grid");
        const std::uint8_t *layer = map.gridLayer(probe.z());
        const SliceGeometry g = geometry(map);
        const Eigen::Vector3i n = map.gridSize();
        const int f = params_.downsample;
        const int b = params_.borderPixels;
        constexpr std::uint8_t unknownState = std::uint8_t(VoxelState::Unknown);
        constexpr std::uint8_t occupiedState = std::uint8_t(VoxelState::Occupied);
        image.create(g.rows, g.cols, CV_8UC1);
        // Per grid column x, over the f grid rows of the current image row: unknown and
        // occupied voxels (downsample > 1; at most 16 each). Counting per grid column first
        // keeps the inner loop a vectorisable pass over contiguous states.
        std::vector<std::uint8_t> unknownAt(f > 1 ? std::size_t(n.x()) : 0);
        std::vector<std::uint8_t> occupiedAt(unknownAt.size());
        for (int r = 0; r < g.rows; ++r)
        {
            unsigned char *row = image.ptr<unsigned char>(r);
            if (r < b || r >= g.rows - b)
            {
                std::fill(row, row + g.cols, kFree);  // the dark frame's top and bottom
                continue;
            }
            const int by = g.rows - 1 - r;  // image row 0 is the highest y
            if (f == 1)
            {
                // One compare per pixel on a contiguous grid row: the compiler vectorises it.
                const std::uint8_t *states = layer + std::size_t(by) * std::size_t(n.x());
                for (int x = 0; x < n.x(); ++x)
                    row[x] = states[x] == unknownState    ? kUnknown
                             : states[x] == occupiedState ? occupied
                                                          : kFree;
            }
            else
            {
                std::fill(unknownAt.begin(), unknownAt.end(), 0);
                std::fill(occupiedAt.begin(), occupiedAt.end(), 0);
                const int y0 = by * f, y1 = std::min(n.y(), y0 + f);
                for (int y = y0; y < y1; ++y)
                {
                    const std::uint8_t *states = layer + std::size_t(y) * std::size_t(n.x());
                    for (int x = 0; x < n.x(); ++x)
                    {
                        unknownAt[std::size_t(x)] += states[x] == unknownState;
                        occupiedAt[std::size_t(x)] += states[x] == occupiedState;
                    }
                }
                for (int c = 0; c < g.cols; ++c)
                {
                    const int x0 = c * f, x1 = std::min(n.x(), x0 + f);
                    int unknown = 0, occupiedCount = 0;
                    for (int x = x0; x < x1; ++x)
                    {
                        unknown += unknownAt[std::size_t(x)];
                        occupiedCount += occupiedAt[std::size_t(x)];
                    }
                    // Unknown when more than half of the covered voxels are.
                    row[c] = 2 * unknown > (x1 - x0) * (y1 - y0) ? kUnknown
                             : occupiedCount > 0                 ? occupied
                                                                 : kFree;
                }
            }
            // The dark frame's left and right sides.
            std::fill(row, row + std::min(b, g.cols), kFree);
            std::fill(row + std::max(0, g.cols - b), row + g.cols, kFree);
        }
    }

    std::vector<FrontierRegion> FrontierDetector::blobs(const cv::Mat &binary,
                                                        const SliceGeometry &g, double z,
                                                        BlobScratch &scratch) const
    {
        // SimpleBlobDetector's findBlobs() and keypoint step for one binary image (the
        // threshold pass at 127 and the grouping across thresholds are identities here: the
        // image is binary already and there is one threshold), with its filters in its order
        // and its float parameters: minArea, minInertiaRatio and minConvexity are floats there,
        // and the maximum of each is FLT_MAX.
        const float minArea = float(params_.minBlobArea / (g.pixelSize * g.pixelSize));
        const float minInertiaRatio = float(params_.minInertiaRatio);
        const float minConvexity = float(params_.minConvexity);
        cv::findContours(binary, scratch.contours, cv::RETR_LIST, cv::CHAIN_APPROX_NONE);
        std::vector<FrontierRegion> regions;
        for (const std::vector<cv::Point> &contour : scratch.contours)
        {
            // Most contours are specks and holes the area filter drops: their area (exactly the
            // moments' m00) is one integer pass, so their full moments are never computed.
            const double area = 0.5 * double(std::llabs(twiceSignedArea(contour)));
            if (area < minArea || area >= FLT_MAX)
                continue;
            const cv::Moments m = cv::moments(contour);
            double confidence = 1.0;
            if (params_.filterByInertia)
            {
                const double denominator =
                    std::sqrt(std::pow(2 * m.mu11, 2) + std::pow(m.mu20 - m.mu02, 2));
                double ratio = 1.0;
                if (denominator > 1e-2)
                {
                    const double cosmin = (m.mu20 - m.mu02) / denominator;
                    const double sinmin = 2 * m.mu11 / denominator;
                    const double cosmax = -cosmin;
                    const double sinmax = -sinmin;
                    const double imin = 0.5 * (m.mu20 + m.mu02) - 0.5 * (m.mu20 - m.mu02) * cosmin -
                                        m.mu11 * sinmin;
                    const double imax = 0.5 * (m.mu20 + m.mu02) - 0.5 * (m.mu20 - m.mu02) * cosmax -
                                        m.mu11 * sinmax;
                    ratio = imin / imax;
                }
                if (ratio < minInertiaRatio || ratio >= FLT_MAX)
                    continue;
                confidence = ratio * ratio;
            }
            const double hull = convexHullArea(contour, scratch);
            if (std::fabs(hull) < DBL_EPSILON)
                continue;
            const double convexity = m.m00 / hull;
            if (convexity < minConvexity || convexity >= FLT_MAX)
                continue;
            if (m.m00 == 0.0)
                continue;
            const cv::Point2d location(m.m10 / m.m00, m.m01 / m.m00);
            if (binary.at<unsigned char>(cvRound(location.y), cvRound(location.x)) != kUnknown)
                continue;
            // Radius: the median distance from the centre to the contour points (the mean of
            // the two middle ones for an even count); selection finds the same order statistics
            // as a full sort.
            std::vector<double> &d = scratch.distances;
            d.resize(contour.size());
            for (std::size_t i = 0; i < contour.size(); ++i)
                d[i] = cv::norm(location - cv::Point2d(contour[i]));
            const std::size_t upper = d.size() / 2, lower = (d.size() - 1) / 2;
            std::nth_element(d.begin(), d.begin() + std::ptrdiff_t(upper), d.end());
            const double dUpper = d[upper];
            const double dLower =
                lower == upper ? dUpper
                               : *std::max_element(d.begin(), d.begin() + std::ptrdiff_t(upper));
            const double blobRadius = (dLower + dUpper) / 2.;
            // The keypoint: the confidence-weighted mean of the one centre, in float, with
            // size (a diameter) 2 * radius in float.
            cv::Point2d sum(0, 0);
            sum += confidence * location;
            sum *= (1. / confidence);
            const cv::Point2f pt = sum;
            const float size = float(blobRadius) * 2.0f;
            const double radius = 0.5 * double(size) * g.pixelSize;
            regions.push_back({g.toWorld(pt.x, pt.y, z), radius, 4.0 * radius * radius});
        }
        return regions;
    }

    std::vector<FrontierRegion> FrontierDetector::detectSlice(const OccupancyMap &map,
                                                              double z) const
    {
        cv::Mat binary;
        fillSlice(map, z, kFree, binary);
        BlobScratch scratch;
        return blobs(binary, geometry(map), z, scratch);
    }

    std::vector<FrontierRegion> FrontierDetector::detect(const OccupancyMap &map) const
    {
        const SliceGeometry g = geometry(map);
        const std::vector<double> heights = sliceHeights(map);
        cv::Mat binary;
        BlobScratch scratch;
        std::vector<FrontierRegion> all;
        for (std::size_t k = 0; k < heights.size(); ++k)
        {
            // Occupied pixels drawn dark like free ones: the image the detector binarises.
            fillSlice(map, heights[k], kFree, binary);
            std::vector<FrontierRegion> regions = blobs(binary, g, heights[k], scratch);
            if (!params_.debugDirectory.empty())
                writeDebugImage(sliceImage(map, heights[k]), regions, g, k);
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
