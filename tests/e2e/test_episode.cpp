#define BOOST_TEST_MODULE Episode
#include <boost/test/unit_test.hpp>

#include <filesystem>
#include <opencv2/videoio.hpp>

#include "hire/episode/Episode.h"

using namespace hire;

namespace
{
    episode::EpisodeConfig smallCorridor(int seed)
    {
        episode::EpisodeConfig c;
        c.world = "corridor";
        c.seed = seed;
        c.worldOptions.size = Vec3(16, 5, 2.5);
        c.timeLimit = 400;
        c.pictures = false;
        return c;
    }
}  // namespace

BOOST_AUTO_TEST_CASE(hire_explores_a_small_corridor_completely_without_collisions)
{
    const episode::EpisodeResult r = episode::runEpisode(smallCorridor(1));
    const auto &j = r.summary;
    BOOST_TEST_MESSAGE(j.dump(2));
    BOOST_TEST(j["completed"].get<bool>());
    BOOST_TEST(j["coverage"].get<double>() >= 0.95);
    BOOST_TEST(j["collisions_static"].get<int>() == 0);
    BOOST_TEST(j["trajectory_length_m"].get<double>() > 10.0);
    // The known-map reference: it sees 95 % of the viewable cells, its tour runs along the
    // 16 m corridor (at least 16 - 2 x 5 m camera range - rounding), and efficiency is the
    // flown length over it.
    BOOST_TEST(j["reference_coverage"].get<double>() >= 0.95);
    BOOST_TEST(j["reference_views"].get<int>() > 0);
    const double reference = j["reference_length_m"].get<double>();
    BOOST_TEST(reference > 5.0);
    BOOST_TEST(j["efficiency"].get<double>() == j["trajectory_length_m"].get<double>() / reference);
    // Coverage never decreases by more than rounding (the map only learns in a static world).
    for (std::size_t i = 1; i < r.progress.size(); ++i)
        BOOST_TEST(r.progress[i].coverage >= r.progress[i - 1].coverage - 1e-3);
}

namespace
{
    /// The summary without the fields that measure the machine (wall clock, planner times).
    nlohmann::json withoutWallClock(nlohmann::json j)
    {
        for (const char *key : {"wall_time_s", "real_time_factor", "planner_time_ms",
                                "component_time_ms", "load_average", "jobs", "reference_time_s"})
            j.erase(key);
        return j;
    }
}  // namespace

BOOST_AUTO_TEST_CASE(same_seed_same_mission)
{
    auto c = smallCorridor(2);
    c.timeLimit = 120;
    const auto a = episode::runEpisode(c).summary, b = episode::runEpisode(c).summary;
    BOOST_TEST(a["budget_hits"].get<int>() == 0);
    BOOST_TEST(withoutWallClock(a).dump(2) == withoutWallClock(b).dump(2));
    c.seed = 3;
    const auto other = episode::runEpisode(c).summary;
    BOOST_TEST(other["trajectory_length_m"].get<double>() !=
               a["trajectory_length_m"].get<double>());
}

BOOST_AUTO_TEST_CASE(reference_tour_can_be_switched_off)
{
    auto c = smallCorridor(1);
    c.timeLimit = 2;
    c.referenceTour = false;
    const auto j = episode::runEpisode(c).summary;
    for (const char *key : {"reference_length_m", "reference_views", "reference_coverage",
                            "reference_time_s", "efficiency"})
        BOOST_TEST(j.at(key).is_null(), key);
}

BOOST_AUTO_TEST_CASE(video_has_one_frame_per_period)
{
    auto c = smallCorridor(1);
    c.timeLimit = 10;
    c.videoEvery = 1.0;
    c.outDir = (std::filesystem::temp_directory_path() / "hire-test-video").string();
    std::filesystem::remove_all(c.outDir);
    episode::runEpisode(c);
    cv::VideoCapture video(c.outDir + "/exploration.avi");
    BOOST_TEST_REQUIRE(video.isOpened());
    int frames = 0;
    cv::Mat frame;
    while (video.read(frame))
        ++frames;
    BOOST_TEST(frames == 10);  // t = 0, 1, ..., 9 of a 10 s mission
    std::filesystem::remove_all(c.outDir);
}

BOOST_AUTO_TEST_CASE(bad_configuration_is_refused)
{
    auto c = smallCorridor(1);
    c.timeLimit = -5;
    BOOST_CHECK_THROW(episode::runEpisode(c), InvalidInput);
    c = smallCorridor(1);
    c.world = "no-such-world";
    BOOST_CHECK_THROW(episode::runEpisode(c), InvalidInput);
    c = smallCorridor(1);
    c.planner = "no-such-planner";
    BOOST_CHECK_THROW(episode::runEpisode(c), InvalidInput);
}
