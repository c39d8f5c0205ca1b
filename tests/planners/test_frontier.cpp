#define BOOST_TEST_MODULE FrontierDetector
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "hire/planners/hire/FrontierDetector.h"

using hire::Box3;
using hire::InvalidInput;
using hire::OccupancyMap;
using hire::Vec3;
using hire::VoxelState;
using hire::planners::FrontierDetector;
using hire::planners::FrontierDetectorParams;
using hire::planners::FrontierRegion;

namespace
{
    std::unique_ptr<OccupancyMap> makeMap(const Vec3 &lo, const Vec3 &hi, double resolution = 0.1)
    {
        hire::MapParams p;
        p.resolution = resolution;
        p.bounds = Box3(lo, hi);
        p.distanceField = false;
        return std::make_unique<OccupancyMap>(p);
    }

    /// A known-free map (10 x 6 x 2.4 m, deliberately not square) with one unknown square.
    std::unique_ptr<OccupancyMap> freeMapWithUnknownSquare(const Vec3 &lo, const Vec3 &hi,
                                                           double resolution = 0.1)
    {
        auto map = makeMap(Vec3(0, 0, 0), Vec3(10, 6, 2.4), resolution);
        map->setBox(map->bounds(), VoxelState::Free);
        map->setBox(Box3(lo, hi), VoxelState::Unknown);
        return map;
    }

    bool throwsNaming(const std::function<void()> &f, const std::string &name)
    {
        try
        {
            f();
        }
        catch (const InvalidInput &e)
        {
            return std::string(e.what()).find(name) != std::string::npos;
        }
        return false;
    }
}  // namespace

BOOST_AUTO_TEST_CASE(single_unknown_square_gives_one_blob_per_cutting_slice)
{
    // Unknown 2 x 2 m square centred at (7, 3), voxel centres z in [0.95, 1.45]: of the slices
    // 0.15, 0.45, ..., 2.25 only 1.05 and 1.35 cut it.
    auto map = freeMapWithUnknownSquare(Vec3(6, 2, 0.9), Vec3(8, 4, 1.5));
    FrontierDetector detector;
    const std::vector<FrontierRegion> regions = detector.detect(*map);
    BOOST_REQUIRE_EQUAL(regions.size(), 2u);
    BOOST_TEST(regions[0].center.z() == 1.05, boost::test_tools::tolerance(1e-9));
    BOOST_TEST(regions[1].center.z() == 1.35, boost::test_tools::tolerance(1e-9));
    for (const FrontierRegion &r : regions)
    {
        BOOST_TEST_MESSAGE("blob at " << r.center.transpose() << " radius " << r.radius);
        BOOST_TEST(std::abs(r.center.x() - 7.0) < 0.02);
        BOOST_TEST(std::abs(r.center.y() - 3.0) < 0.02);
        BOOST_TEST(r.radius > 0.9);
        BOOST_TEST(r.radius < 1.2);
        BOOST_TEST(r.weight == 4.0 * r.radius * r.radius, boost::test_tools::tolerance(1e-9));
    }
}

BOOST_AUTO_TEST_CASE(blob_centre_follows_the_region)
{
    // Same shape elsewhere, near the top-left of the image (low x, high y): catches a flipped
    // row or column mapping.
    auto map = freeMapWithUnknownSquare(Vec3(1, 3.5, 0), Vec3(3, 5.5, 2.4));
    const auto regions = FrontierDetector().detectSlice(*map, 1.05);
    BOOST_REQUIRE_EQUAL(regions.size(), 1u);
    BOOST_TEST(std::abs(regions[0].center.x() - 2.0) < 0.02);
    BOOST_TEST(std::abs(regions[0].center.y() - 4.5) < 0.02);
}

BOOST_AUTO_TEST_CASE(fully_known_map_has_no_blobs)
{
    auto map = makeMap(Vec3(0, 0, 0), Vec3(10, 6, 2.4));
    map->setBox(map->bounds(), VoxelState::Free);
    map->setBox(Box3(Vec3(3, 3, 0), Vec3(5, 4, 2.4)), VoxelState::Occupied);
    FrontierDetectorParams p;
    p.occupiedGrey = 100;  // a third grey level is still dark for the detector
    FrontierDetector detector(p);
    BOOST_TEST(detector.detect(*map).empty());
    const cv::Mat image = detector.sliceImage(*map, 1.05);
    int row = 0, col = 0;
    BOOST_REQUIRE(detector.geometry(*map).toPixel(4.05, 3.55, row, col));
    BOOST_TEST(int(image.at<unsigned char>(row, col)) == 100);
    BOOST_REQUIRE(detector.geometry(*map).toPixel(1.05, 1.05, row, col));
    BOOST_TEST(int(image.at<unsigned char>(row, col)) == 0);
}

BOOST_AUTO_TEST_CASE(min_area_is_converted_with_the_resolution)
{
    // 0.6 x 0.6 m (< 1 m^2) is ignored, 1.5 x 1.5 m is found, at 0.1 m.
    BOOST_TEST(FrontierDetector()
                   .detect(*freeMapWithUnknownSquare(Vec3(4, 2, 0), Vec3(4.6, 2.6, 2.4)))
                   .empty());
    BOOST_TEST(!FrontierDetector()
                    .detect(*freeMapWithUnknownSquare(Vec3(4, 2, 0), Vec3(5.5, 3.5, 2.4)))
                    .empty());
    // At 0.2 m, 1 m^2 is 25 px: a 2 x 2 m square (10 x 10 px, contour area 81 px) is found, which
    // a hard-coded 100 px limit would have dropped; 0.6 x 0.6 m (contour area 4 px) is not.
    FrontierDetector detector;
    const auto big =
        detector.detectSlice(*freeMapWithUnknownSquare(Vec3(6, 2, 0), Vec3(8, 4, 2.4), 0.2), 1.1);
    BOOST_REQUIRE_EQUAL(big.size(), 1u);
    BOOST_TEST(std::abs(big[0].center.x() - 7.0) < 0.05);
    BOOST_TEST(std::abs(big[0].center.y() - 3.0) < 0.05);
    BOOST_TEST(
        detector
            .detectSlice(*freeMapWithUnknownSquare(Vec3(6, 2, 0), Vec3(6.6, 2.6, 2.4), 0.2), 1.1)
            .empty());
}

BOOST_AUTO_TEST_CASE(pixel_world_mapping_is_exact_on_a_non_square_map)
{
    // 8 x 3 m at 0.1 m: 80 columns (x) by 30 rows (y), row 0 at the highest y.
    auto map = makeMap(Vec3(-3, 1, 0), Vec3(5, 4, 1));
    map->setBox(map->bounds(), VoxelState::Free);
    FrontierDetector detector;
    const auto g = detector.geometry(*map);
    BOOST_TEST(g.cols == 80);
    BOOST_TEST(g.rows == 30);
    const std::vector<Vec3> probes = {Vec3(-2.75, 3.85, 0.55), Vec3(4.85, 1.15, 0.55),
                                      Vec3(0.05, 2.45, 0.55)};
    for (const Vec3 &p : probes)
        map->setBox(Box3(p - Vec3::Constant(0.01), p + Vec3::Constant(0.01)), VoxelState::Unknown);
    const cv::Mat image = detector.sliceImage(*map, 0.55);
    BOOST_TEST(image.rows == 30);
    BOOST_TEST(image.cols == 80);
    BOOST_TEST(cv::countNonZero(image) == int(probes.size()));
    for (const Vec3 &p : probes)
    {
        int row = -1, col = -1;
        BOOST_REQUIRE(g.toPixel(p.x(), p.y(), row, col));
        BOOST_TEST(int(image.at<unsigned char>(row, col)) == 255);
        const Vec3 back = g.toWorld(col, row, p.z());
        BOOST_TEST((back - p).norm() < 1e-9);
    }
    int row = -1, col = -1;
    BOOST_REQUIRE(g.toPixel(-2.75, 3.85, row, col));
    BOOST_TEST(row == 1);  // second row from the top (the top one is y in [3.9, 4.0))
    BOOST_TEST(col == 2);
    BOOST_TEST(!g.toPixel(5.01, 2.0, row, col));
    BOOST_TEST(!g.toPixel(0.0, 0.99, row, col));
}

BOOST_AUTO_TEST_CASE(dark_frame_follows_rows_and_cols_of_a_non_square_image)
{
    // Fully unknown 8 x 3 m map: everything bright but a one-pixel frame. The authors' frame
    // swapped width and height, which on this map would leave bright pixels on the right edge.
    auto map = makeMap(Vec3(-3, 1, 0), Vec3(5, 4, 1));
    FrontierDetector detector;
    const cv::Mat image = detector.sliceImage(*map, 0.55);
    BOOST_TEST(cv::countNonZero(image.row(0)) == 0);
    BOOST_TEST(cv::countNonZero(image.row(image.rows - 1)) == 0);
    BOOST_TEST(cv::countNonZero(image.col(0)) == 0);
    BOOST_TEST(cv::countNonZero(image.col(image.cols - 1)) == 0);
    BOOST_TEST(cv::countNonZero(image) == (image.rows - 2) * (image.cols - 2));
    // ... and the whole map is one frontier centred on it.
    const auto regions = detector.detectSlice(*map, 0.55);
    BOOST_REQUIRE_EQUAL(regions.size(), 1u);
    BOOST_TEST(std::abs(regions[0].center.x() - 1.0) < 0.02);
    BOOST_TEST(std::abs(regions[0].center.y() - 2.5) < 0.02);
}

BOOST_AUTO_TEST_CASE(elongated_unexplored_corridor_is_kept)
{
    // 40 x 5 m corridor explored up to x = 12: the rest is one long blob (inertia ratio ~0.03).
    auto map = makeMap(Vec3(0, 0, 0), Vec3(40, 5, 2.5));
    map->setBox(Box3(Vec3(0, 0, 0), Vec3(12, 5, 2.5)), VoxelState::Free);
    const auto regions = FrontierDetector().detectSlice(*map, 1.05);
    BOOST_REQUIRE_EQUAL(regions.size(), 1u);
    BOOST_TEST(regions[0].center.x() > 20.0);
    BOOST_TEST(std::abs(regions[0].center.y() - 2.5) < 0.05);
    FrontierDetectorParams p;
    p.filterByInertia = true;  // the authors' default inertia filter drops it
    BOOST_TEST(FrontierDetector(p).detectSlice(*map, 1.05).empty());
}

BOOST_AUTO_TEST_CASE(slice_heights_follow_spacing_and_margin)
{
    auto map = makeMap(Vec3(0, 0, 0), Vec3(4, 4, 2.5));
    const auto z = FrontierDetector().sliceHeights(*map);
    BOOST_REQUIRE_EQUAL(z.size(), 8u);
    for (std::size_t k = 0; k < z.size(); ++k)
        BOOST_TEST(z[k] == 0.15 + 0.3 * k, boost::test_tools::tolerance(1e-9));
    FrontierDetectorParams p;
    p.sliceSpacing = 1.0;
    p.sliceMargin = 0.5;
    const auto z2 = FrontierDetector(p).sliceHeights(*map);
    BOOST_REQUIRE_EQUAL(z2.size(), 2u);
    BOOST_TEST(z2[1] == 1.5, boost::test_tools::tolerance(1e-9));
    p.sliceMargin = 2.0;  // no room left: one slice at mid height
    const auto z3 = FrontierDetector(p).sliceHeights(*map);
    BOOST_REQUIRE_EQUAL(z3.size(), 1u);
    BOOST_TEST(z3[0] == 1.25, boost::test_tools::tolerance(1e-9));
}

BOOST_AUTO_TEST_CASE(downsampled_images_find_the_same_region)
{
    auto map = freeMapWithUnknownSquare(Vec3(6, 2, 0.9), Vec3(8, 4, 1.5));
    FrontierDetectorParams p;
    p.downsample = 3;
    FrontierDetector detector(p);
    const cv::Mat image = detector.sliceImage(*map, 1.05);
    BOOST_TEST(image.cols == 34);  // ceil(100 / 3)
    BOOST_TEST(image.rows == 20);
    const auto regions = detector.detectSlice(*map, 1.05);
    BOOST_REQUIRE_EQUAL(regions.size(), 1u);
    BOOST_TEST(std::abs(regions[0].center.x() - 7.0) < 0.15);
    BOOST_TEST(std::abs(regions[0].center.y() - 3.0) < 0.15);
    BOOST_TEST(std::abs(regions[0].radius - 1.0) < 0.25);
}

BOOST_AUTO_TEST_CASE(debug_images_are_written)
{
    const std::filesystem::path dir =
        std::filesystem::path(HIRE_BINARY_DIR) / "test_output" / "frontier_debug";
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    auto map = freeMapWithUnknownSquare(Vec3(6, 2, 0.9), Vec3(8, 4, 1.5));
    FrontierDetectorParams p;
    p.debugDirectory = dir.string();
    FrontierDetector detector(p);
    detector.detect(*map);
    const std::size_t slices = detector.sliceHeights(*map).size();
    for (std::size_t k = 0; k < slices; ++k)
    {
        const cv::Mat img = cv::imread((dir / ("slice_" + std::to_string(k) + ".png")).string());
        BOOST_REQUIRE(!img.empty());
        BOOST_TEST(img.cols == 100);
        BOOST_TEST(img.rows == 60);
    }
    p.debugDirectory = (dir / "missing" / "deeper").string();
    BOOST_TEST(throwsNaming([&] { FrontierDetector(p).detect(*map); }, "debug image"));
}

BOOST_AUTO_TEST_CASE(bad_parameters_and_inputs_throw)
{
    auto make = [](auto edit)
    {
        FrontierDetectorParams p;
        edit(p);
        return [p] { FrontierDetector d(p); };
    };
    BOOST_TEST(throwsNaming(make([](auto &p) { p.sliceSpacing = 0.0; }), "sliceSpacing"));
    BOOST_TEST(throwsNaming(make([](auto &p) { p.sliceSpacing = -0.3; }), "sliceSpacing"));
    BOOST_TEST(throwsNaming(make([](auto &p) { p.sliceSpacing = NAN; }), "sliceSpacing"));
    BOOST_TEST(throwsNaming(make([](auto &p) { p.sliceMargin = -1; }), "sliceMargin"));
    BOOST_TEST(throwsNaming(make([](auto &p) { p.downsample = 0; }), "downsample"));
    BOOST_TEST(throwsNaming(make([](auto &p) { p.minBlobArea = 0; }), "minBlobArea"));
    BOOST_TEST(throwsNaming(make([](auto &p) { p.minConvexity = 1.5; }), "minConvexity"));
    BOOST_TEST(throwsNaming(make([](auto &p) { p.minInertiaRatio = NAN; }), "minInertiaRatio"));
    BOOST_TEST(throwsNaming(make([](auto &p) { p.borderPixels = -1; }), "borderPixels"));
    BOOST_TEST(throwsNaming(make([](auto &p) { p.occupiedGrey = 200; }), "occupiedGrey"));
    auto map = makeMap(Vec3(0, 0, 0), Vec3(4, 4, 2.5));
    FrontierDetector detector;
    BOOST_TEST(throwsNaming([&] { detector.sliceImage(*map, NAN); }, "slice height"));
    BOOST_TEST(throwsNaming([&] { detector.sliceImage(*map, 2.6); }, "outside the map"));
    BOOST_TEST(throwsNaming([&] { detector.sliceImage(*map, -0.01); }, "outside the map"));
}
