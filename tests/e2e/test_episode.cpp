#define BOOST_TEST_MODULE Episode
#include <boost/test/unit_test.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <opencv2/videoio.hpp>
#include <string>

#include "hire/episode/Episode.h"
#include "hire/planners/PlannerFactory.h"
#include "hire/planners/frontier/FrontierPlannerBase.h"
#include "hire/planners/hire/HIRE.h"
#include "hire/planners/nbvp/NBVP.h"
#include "hire/sim/WorldLoader.h"
#include "hire/spaces/PositionYawStateSpace.h"
#include "hire/validity/OctomapValidity.h"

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
        for (const std::string &key : episode::machineFields())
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
    BOOST_TEST(a["peak_rss_mb"].get<double>() > 10.0);  // measured (MiB), not a placeholder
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

// The episode folder's provenance and, on request, the planner's final roadmap as GraphML
// (PlannerData::printGraphML): one node per roadmap node, "x,y,z,yaw" inside the world's
// bounds, each undirected edge in both directions.
BOOST_AUTO_TEST_CASE(episode_folders_hold_provenance_and_the_roadmap_graphml)
{
    auto c = smallCorridor(1);
    c.timeLimit = 20;
    c.pictures = false;
    c.referenceTour = false;
    c.roadmapGraphml = true;
    c.outDir = (std::filesystem::temp_directory_path() / "hire-test-graphml").string();
    std::filesystem::remove_all(c.outDir);
    episode::runEpisode(c);
    for (const char *f : {"config.yaml", "build.json"})
        BOOST_TEST(std::filesystem::file_size(c.outDir + "/" + f) > 10u, f);
    std::ifstream in(c.outDir + "/roadmap.graphml");
    std::size_t nodes = 0, edges = 0, inBounds = 0;
    const sim::World w = sim::loadWorld(c.world, c.worldOptions);
    for (std::string line; std::getline(in, line);)
    {
        nodes += line.find("<node ") != std::string::npos;
        edges += line.find("<edge ") != std::string::npos;
        const auto at = line.find("<data key=\"key0\">");
        double x, y, z, yaw;
        if (at != std::string::npos &&
            std::sscanf(line.c_str() + at + 17, "%lf,%lf,%lf,%lf", &x, &y, &z, &yaw) == 4)
            inBounds += w.bounds.contains(Vec3(x, y, z)) ? 1 : 0;
    }
    BOOST_TEST(nodes > 10u);
    BOOST_TEST(inBounds == nodes);
    BOOST_TEST(edges > 0u);
    BOOST_TEST(edges % 2 == 0u);
    std::filesystem::remove_all(c.outDir);
}

// replay.json (docs/replay.md): a frame every period and one at the end; its voxel changes are
// a consistent set history (a voxel is added only when absent, removed only when present) whose
// sum is summary.json's occupied_voxels; roadmap edges name nodes it defined. Recording reads the
// map and the planner only: the mission is the one without a replay.
BOOST_AUTO_TEST_CASE(the_replay_is_the_mission_frame_by_frame_and_changes_nothing)
{
    auto c = smallCorridor(1);
    c.timeLimit = 30;
    c.referenceTour = false;
    const std::string dir = (std::filesystem::temp_directory_path() / "hire-test-replay").string();
    c.outDir = dir + "/without";
    std::filesystem::remove_all(dir);
    const nlohmann::json plain = episode::runEpisode(c).summary;
    c.outDir = dir + "/with";
    c.replayEvery = 2.0;
    const nlohmann::json recorded = episode::runEpisode(c).summary;
    BOOST_TEST(withoutWallClock(plain).dump(2) == withoutWallClock(recorded).dump(2));
    BOOST_TEST(!std::filesystem::exists(dir + "/without/replay.json"));

    std::ifstream in(c.outDir + "/replay.json");
    const nlohmann::json replay = nlohmann::json::parse(in);
    const auto &frames = replay.at("frames");
    BOOST_TEST_REQUIRE(frames.size() == 16u);  // t = 0, 2, ..., 28 and the end, 30
    BOOST_TEST(frames[1].at("t").get<double>() == 2.0);
    BOOST_TEST(frames.back().at("t").get<double>() ==
               recorded.at("exploration_time_s").get<double>());
    const auto n = replay.at("grid_size").get<std::array<std::size_t, 3>>();
    std::vector<bool> occupied(n[0] * n[1] * n[2], false);
    std::size_t count = 0, badChanges = 0, nodes = 0, badEdges = 0;
    for (const auto &f : frames)
    {
        for (const std::size_t lin : f.at("add").get<std::vector<std::size_t>>())
        {
            badChanges += lin >= occupied.size() || occupied[lin];
            occupied.at(lin) = true;
            ++count;
        }
        for (const std::size_t lin : f.at("del").get<std::vector<std::size_t>>())
        {
            badChanges += !occupied.at(lin);
            occupied[lin] = false;
            --count;
        }
        if (f.contains("nodes"))
            nodes += f["nodes"].size();
        for (const auto &e : f.value("roadmap_add", nlohmann::json::array()))
            badEdges += e[0].get<std::size_t>() >= nodes || e[1].get<std::size_t>() >= nodes;
    }
    BOOST_TEST(badChanges == 0u);
    BOOST_TEST(count > 1000u);
    BOOST_TEST(count == recorded.at("occupied_voxels").get<std::size_t>());
    BOOST_TEST(replay.at("occupied_voxels").get<std::size_t>() == count);
    BOOST_TEST(frames.back().at("known").get<std::size_t>() ==
               recorded.at("known_voxels").get<std::size_t>());
    BOOST_TEST(nodes > 10u);
    BOOST_TEST(badEdges == 0u);
    std::filesystem::remove_all(dir);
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

// A replay asked for (a configuration's run.replay_every, or --replay) with nowhere to write it
// is refused before the mission, whichever way it was asked for.
BOOST_AUTO_TEST_CASE(a_replay_without_an_out_folder_is_refused)
{
    auto c = smallCorridor(1);
    c.replayEvery = 1.0;
    BOOST_CHECK_EXCEPTION(episode::runEpisode(c), InvalidInput,
                          [](const InvalidInput &e)
                          { return std::string(e.what()).find("run.out") != std::string::npos; });
}

BOOST_AUTO_TEST_CASE(planners_plan_for_the_camera_that_maps)
{
    using namespace episode;
    // A 60 x 40 deg camera of 3 m range with the default depth_max_range (5 m): every planner's
    // view model takes the camera's fields of view and the shorter range, and the map clears
    // no-return pixels to 3 m, not 5 m (past it the camera sees nothing).
    EpisodeConfig cfg;
    cfg.simulator.camera.hfovDeg = 60.0;
    cfg.simulator.camera.vfovDeg = 40.0;
    cfg.simulator.camera.range = 3.0;
    BOOST_TEST(sensorRange(cfg) == 3.0);
    BOOST_TEST(explorerParams(cfg).depthMaxRange == 3.0);
    MapParams mp;
    mp.bounds = Box3(Vec3(0, 0, 0), Vec3(4, 4, 2));
    auto map = std::make_shared<OccupancyMap>(mp);
    auto si = std::make_shared<ompl::base::SpaceInformation>(
        std::make_shared<spaces::PositionYawStateSpace>(mp.bounds));
    validity::installOctomapValidity(si, map);
    si->setup();
    for (const std::string &name : planners::explorationPlannerNames())
    {
        BOOST_TEST_CONTEXT(name)
        {
            cfg.planner = name;
            const ompl::base::PlannerPtr p = makePlanner(cfg, si, map);
            const planners::InformationGainParams *g = nullptr;
            if (auto *h = dynamic_cast<planners::HIRE *>(p.get()))
                g = &h->gainParams();
            else if (auto *n = dynamic_cast<planners::NBVP *>(p.get()))
                g = &n->gainParams();
            else if (auto *f = dynamic_cast<planners::FrontierPlannerBase *>(p.get()))
                g = &f->gainParams();
            BOOST_REQUIRE(g != nullptr);
            BOOST_TEST(g->hfovDeg == 60.0);
            BOOST_TEST(g->vfovDeg == 40.0);
            BOOST_TEST(g->range == 3.0);
        }
    }
    cfg.planner = "hire";
    cfg.explorer.depthMaxRange = 2.0;  // now the shorter one
    BOOST_TEST(sensorRange(cfg) == 2.0);
    cfg.plannerParams = {{"alpha", "7"}};
    BOOST_CHECK_THROW(makePlanner(cfg, si, map), hire::InvalidInput);
}
