#define BOOST_TEST_MODULE WorldCli
#include <boost/test/unit_test.hpp>

#include <sys/wait.h>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "sim/SimTestUtil.h"

namespace fs = std::filesystem;

namespace
{
    const fs::path kTool = fs::path(HIRE_BINARY_DIR) / "demos" / "hire_world";

    /// Runs hire_world with the arguments; returns its exit code and standard output.
    int run(const std::string &args, std::string &out)
    {
        return hire::test::runCommand(kTool.string() + " " + args + " 2>/dev/null", out);
    }

    bool haveTool()
    {
        if (fs::exists(kTool))
            return true;
        BOOST_TEST_MESSAGE("skipped: " << kTool
                                       << " not built (cmake --build . --target hire_world)");
        return false;
    }
}  // namespace

BOOST_AUTO_TEST_CASE(summary_of_the_shared_corridor)
{
    const fs::path world = fs::path(HIRE_SHARED_WORLDS) / "sdf" / "corridor_dynamic_9.world";
    if (!haveTool())
        return;
    if (!fs::exists(world))
    {
        BOOST_TEST_MESSAGE("skipped: " << world << " not found (HIRE_SHARED_WORLDS)");
        return;
    }
    std::string out;
    BOOST_REQUIRE(run(world.string(), out) == 0);
    const auto j = nlohmann::json::parse(out);
    BOOST_TEST(j["name"].get<std::string>() == "corridor_dynamic_9");
    BOOST_TEST(j["counts"]["boxes"].get<int>() == 13);
    BOOST_TEST(j["counts"]["people"].get<int>() == 9);
    BOOST_TEST(j["people_speeds_mps"].size() == 9u);
    BOOST_TEST(j["people_speeds_mps"][0].get<double>() == 0.5);
    BOOST_TEST(std::abs(j["bounds"]["max"][0].get<double>() - 40.575) < 1e-3);
    BOOST_TEST(j["start"]["note"].get<std::string>().empty());
    // 40.85 x 4.85 x 2.5 m inside the walls minus the nine boxes.
    const double volume = j["reachable"]["free_volume_m3"].get<double>();
    BOOST_TEST(volume > 440.0);
    BOOST_TEST(volume < 495.0);
}

BOOST_AUTO_TEST_CASE(start_note_export_and_bad_input)
{
    if (!haveTool())
        return;
    std::string out;
    const fs::path bt = fs::temp_directory_path() / "hire_test_world_cli_office.bt";
    BOOST_REQUIRE(run("office --seed 4 --start 5,-9.95,1 --export-bt " + bt.string(), out) == 0);
    const auto j = nlohmann::json::parse(out);
    BOOST_TEST(!j["start"]["note"].get<std::string>().empty());
    BOOST_TEST(fs::file_size(bt) > 0u);
    std::string back;
    BOOST_REQUIRE(run(bt.string() + " --start 1.15,0,1", back) == 0);
    BOOST_TEST(nlohmann::json::parse(back)["reachable"]["voxels"] == j["reachable"]["voxels"]);
    // The YAML export loads back as the same world.
    const fs::path yaml = fs::temp_directory_path() / "hire_test_world_cli_office.yaml";
    BOOST_REQUIRE(run("office --seed 4 --export-yaml " + yaml.string(), out) == 0);
    const auto exported = nlohmann::json::parse(out);
    BOOST_REQUIRE(run(yaml.string(), back) == 0);
    const auto reloaded = nlohmann::json::parse(back);
    BOOST_TEST(reloaded["reachable"]["voxels"] == exported["reachable"]["voxels"]);
    BOOST_TEST(reloaded["counts"]["boxes"] == exported["counts"]["boxes"]);
    BOOST_TEST(reloaded["bounds"] == exported["bounds"]);
    BOOST_TEST(run("office --export-yaml /nonexistent/dir/w.yaml", out) == 2);
    BOOST_TEST(run("castle", out) == 2);
    BOOST_TEST(run("corridor --start 1,2", out) == 2);
    BOOST_TEST(run("corridor --resolution -1", out) == 2);
    BOOST_TEST(run("/nonexistent/world.yaml", out) == 2);
    BOOST_TEST(run("", out) == 2);
}

BOOST_AUTO_TEST_CASE(reference_tour_on_request)
{
    if (!haveTool())
        return;
    std::string out;
    BOOST_REQUIRE(run("corridor --size 10,4,2.5", out) == 0);
    BOOST_TEST(!nlohmann::json::parse(out).contains("reference_tour"));
    BOOST_REQUIRE(run("corridor --size 10,4,2.5 --reference", out) == 0);
    const auto r = nlohmann::json::parse(out)["reference_tour"];
    // 95 % of the viewable cells seen; the views lie along the 10 m corridor, so the tour is
    // shorter than twice its length and longer than 10 - 2 x 5 m camera range = 0.
    BOOST_TEST(r["coverage"].get<double>() >= 0.95);
    BOOST_TEST(r["views"].size() > 0u);
    BOOST_TEST(r["length_m"].get<double>() > 0.0);
    BOOST_TEST(r["length_m"].get<double>() < 20.0);
}

BOOST_AUTO_TEST_CASE(viewable_volume_and_the_coverage_of_a_map)
{
    if (!haveTool())
        return;
    std::string out;
    // A map that knows every voxel (the office's ground truth exported) covers all of both.
    const fs::path bt = fs::temp_directory_path() / "hire_test_world_cli_map.bt";
    BOOST_REQUIRE(run("office --seed 4 --export-bt " + bt.string(), out) == 0);
    BOOST_REQUIRE(run("office --seed 4 --map " + bt.string(), out) == 0);
    const auto j = nlohmann::json::parse(out);
    BOOST_TEST(j["map"]["coverage"].get<double>() == 1.0);
    BOOST_TEST(j["map"]["coverage_viewable"].get<double>() == 1.0);
    // The office's rooms are all open to the robot: everything free is viewable.
    const double freeVolume = j["reachable"]["free_volume_m3"].get<double>();
    BOOST_TEST(j["reachable"]["viewable_volume_m3"].get<double>() > 0.99 * freeVolume);
    BOOST_TEST(run("office --map /nonexistent/map.bt", out) == 2);
    fs::remove(bt);
    // A real-sensor map: rays of free voxels through holes in walls and floors are free but
    // not viewable (1198 of 1320 m^3).
    const fs::path field = fs::path(HIRE_SHARED_WORLDS) / "octomap" / "field.bt";
    if (!fs::exists(field))
    {
        BOOST_TEST_MESSAGE("skipped: " << field << " not found (HIRE_SHARED_WORLDS)");
        return;
    }
    BOOST_REQUIRE(run(field.string(), out) == 0);
    const auto f = nlohmann::json::parse(out);
    const double viewable = f["reachable"]["viewable_volume_m3"].get<double>();
    BOOST_TEST(viewable > 1150.0);
    BOOST_TEST(viewable < 0.95 * f["reachable"]["free_volume_m3"].get<double>());
}
