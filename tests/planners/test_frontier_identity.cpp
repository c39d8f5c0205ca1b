// FrontierDetector runs SimpleBlobDetector's steps itself; these tests hold it to OpenCV's
// detector, configured as the detector's documentation says, bit for bit and in order, on the
// benchmark's explored maps and on seeded random maps, over the parameters that change the path
// through the steps (downsampling, frame, grey level, inertia and convexity filters).
#define BOOST_TEST_MODULE FrontierDetectorIdentity
#include <boost/test/unit_test.hpp>

#include <cfloat>
#include <cstring>
#include <opencv2/features2d.hpp>
#include <random>
#include <sstream>

#include "../benchmarks/frontier_bench_maps.h"
#include "hire/planners/hire/FrontierDetector.h"

using hire::Box3;
using hire::OccupancyMap;
using hire::Vec3;
using hire::VoxelState;
using hire::planners::FrontierDetector;
using hire::planners::FrontierDetectorParams;
using hire::planners::FrontierRegion;

namespace
{
    /// The reference: OpenCV's SimpleBlobDetector on the slice images, one binarisation at 127,
    /// its keypoints converted as the detector converts its blobs.
    std::vector<FrontierRegion> referenceDetect(const FrontierDetector &detector,
                                                const OccupancyMap &map)
    {
        const FrontierDetectorParams &params = detector.params();
        const hire::planners::SliceGeometry g = detector.geometry(map);
        cv::SimpleBlobDetector::Params p;
        p.minThreshold = 127.0f;
        p.maxThreshold = 128.0f;
        p.thresholdStep = 1.0f;
        p.minRepeatability = 1;
        p.filterByColor = true;
        p.blobColor = 255;
        p.filterByArea = true;
        p.minArea = float(params.minBlobArea / (g.pixelSize * g.pixelSize));
        p.maxArea = FLT_MAX;
        p.filterByCircularity = false;
        p.filterByInertia = params.filterByInertia;
        p.minInertiaRatio = float(params.minInertiaRatio);
        p.maxInertiaRatio = FLT_MAX;
        p.filterByConvexity = true;
        p.minConvexity = float(params.minConvexity);
        p.maxConvexity = FLT_MAX;
        const cv::Ptr<cv::SimpleBlobDetector> blobs = cv::SimpleBlobDetector::create(p);
        std::vector<FrontierRegion> regions;
        for (double z : detector.sliceHeights(map))
        {
            std::vector<cv::KeyPoint> keypoints;
            blobs->detect(detector.sliceImage(map, z), keypoints);
            for (const cv::KeyPoint &k : keypoints)
            {
                const double radius = 0.5 * double(k.size) * g.pixelSize;
                regions.push_back({g.toWorld(k.pt.x, k.pt.y, z), radius, 4.0 * radius * radius});
            }
        }
        return regions;
    }

    bool sameBits(double a, double b)
    {
        return std::memcmp(&a, &b, sizeof a) == 0;
    }

    /// Checks detect() against the reference on map with params; returns the region count.
    std::size_t checkIdentical(const OccupancyMap &map, const FrontierDetectorParams &params,
                               const std::string &what)
    {
        const FrontierDetector detector(params);
        const std::vector<FrontierRegion> expected = referenceDetect(detector, map);
        const std::vector<FrontierRegion> actual = detector.detect(map);
        BOOST_TEST_CONTEXT(what)
        {
            BOOST_REQUIRE_EQUAL(actual.size(), expected.size());
            for (std::size_t i = 0; i < actual.size(); ++i)
            {
                BOOST_TEST_CONTEXT("region " << i)
                {
                    const FrontierRegion &a = actual[i], &e = expected[i];
                    for (int d = 0; d < 3; ++d)
                        BOOST_TEST(sameBits(a.center[d], e.center[d]));
                    BOOST_TEST(sameBits(a.radius, e.radius));
                    BOOST_TEST(sameBits(a.weight, e.weight));
                }
            }
        }
        return actual.size();
    }

    /// Parameter sets that take different paths through the blob steps.
    std::vector<std::pair<std::string, FrontierDetectorParams>> parameterSets()
    {
        std::vector<std::pair<std::string, FrontierDetectorParams>> sets;
        sets.push_back({"defaults", FrontierDetectorParams()});
        FrontierDetectorParams p;
        p.downsample = 2;
        sets.push_back({"downsample 2", p});
        p = FrontierDetectorParams();
        p.downsample = 3;
        p.borderPixels = 0;  // blobs touching the image edge
        p.occupiedGrey = 100;
        sets.push_back({"downsample 3, no frame, grey occupied", p});
        p = FrontierDetectorParams();
        p.filterByInertia = true;  // confidence-weighted centres
        p.minInertiaRatio = 0.05;
        p.minBlobArea = 0.05;
        sets.push_back({"inertia filter, small blobs", p});
        p = FrontierDetectorParams();
        p.minConvexity = 0.9;  // the hull area decides often
        p.minBlobArea = 0.02;
        p.borderPixels = 3;
        sets.push_back({"strict convexity, small blobs, wide frame", p});
        return sets;
    }

    /// A 16 x 12 x 1.2 m map (0.1 m) of random unknown, free and occupied boxes and specks.
    std::unique_ptr<OccupancyMap> randomMap(unsigned seed)
    {
        hire::MapParams mp;
        mp.bounds = Box3(Vec3(0, 0, 0), Vec3(16, 12, 1.2));
        mp.distanceField = false;
        auto map = std::make_unique<OccupancyMap>(mp);
        std::mt19937 rng(seed);
        std::uniform_real_distribution<double> x(0.0, 16.0), y(0.0, 12.0), z(0.0, 1.2);
        std::uniform_real_distribution<double> size(0.1, 4.0);
        const VoxelState states[] = {VoxelState::Unknown, VoxelState::Free, VoxelState::Occupied};
        map->setBox(Box3(Vec3(2, 1, 0), Vec3(14, 11, 1.2)), VoxelState::Free);
        for (int k = 0; k < 80; ++k)
        {
            const Vec3 lo(x(rng), y(rng), z(rng));
            const Vec3 hi = lo + Vec3(size(rng), size(rng), size(rng));
            map->setBox(Box3(lo, hi.cwiseMin(mp.bounds.max())), states[rng() % 3]);
        }
        for (int k = 0; k < 400; ++k)  // specks: one-pixel blobs, holes and bridges
        {
            const Vec3 c(x(rng), y(rng), z(rng));
            map->setBox(Box3(c, c), states[rng() % 3]);
        }
        return map;
    }
}  // namespace

BOOST_AUTO_TEST_CASE(explored_corridor_and_maze_match_simple_blob_detector)
{
    const auto corridor = hire::bench::exploredCorridor();
    const auto maze = hire::bench::exploredMaze();
    std::size_t regions = 0;
    for (const auto &[name, params] : parameterSets())
    {
        regions += checkIdentical(*corridor, params, "corridor, " + name);
        regions += checkIdentical(*maze, params, "maze, " + name);
    }
    BOOST_TEST_MESSAGE(regions << " regions compared");
    BOOST_TEST(regions > 20u);
}

BOOST_AUTO_TEST_CASE(random_maps_match_simple_blob_detector)
{
    std::size_t regions = 0;
    for (unsigned seed = 1; seed <= 8; ++seed)
    {
        const auto map = randomMap(seed);
        for (const auto &[name, params] : parameterSets())
        {
            std::ostringstream what;
            what << "random map " << seed << ", " << name;
            regions += checkIdentical(*map, params, what.str());
        }
    }
    BOOST_TEST_MESSAGE(regions << " regions compared");
    BOOST_TEST(regions > 100u);
}

BOOST_AUTO_TEST_CASE(unknown_and_known_maps_match_simple_blob_detector)
{
    hire::MapParams mp;
    mp.bounds = Box3(Vec3(-3, 1, 0), Vec3(5, 4, 1));  // 80 x 30 pixels
    mp.distanceField = false;
    OccupancyMap unknown(mp);
    OccupancyMap known(mp);
    known.setBox(mp.bounds, VoxelState::Free);
    for (const auto &[name, params] : parameterSets())
    {
        checkIdentical(unknown, params, "unknown map, " + name);
        BOOST_TEST(checkIdentical(known, params, "known map, " + name) == 0u);
    }
}

BOOST_AUTO_TEST_CASE(detect_slice_matches_detect)
{
    const auto map = randomMap(11);
    const FrontierDetector detector;
    std::vector<FrontierRegion> slices;
    for (double z : detector.sliceHeights(*map))
        for (const FrontierRegion &r : detector.detectSlice(*map, z))
            slices.push_back(r);
    const std::vector<FrontierRegion> all = detector.detect(*map);
    BOOST_REQUIRE_EQUAL(slices.size(), all.size());
    for (std::size_t i = 0; i < all.size(); ++i)
    {
        BOOST_TEST((slices[i].center - all[i].center).norm() == 0.0);
        BOOST_TEST(slices[i].radius == all[i].radius);
    }
}
