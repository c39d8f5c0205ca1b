// hire_world W [--seed N] [--start X,Y,Z] [--resolution R] [--map FILE] [--reference]
// [--export-bt FILE] [--export-yaml FILE] [--model-path DIR]...
// Prints a JSON summary of a world: bounds, start (+note), static primitives
// (boxes, cylinders, meshes and their triangles),
// people, reachable free volume of the ground truth and the part of it the default robot can
// reach and see (GroundTruth::computeRobotReach); with --reference, the known-map reference tour
// (ReferenceTour: its length, coverage, views in tour order and the time it took; 0.5-2.5 s);
// with --map, the coverage of an explored map (an episode's map.bt) of both and the largest
// viewable regions it does not know; optionally exports the ground truth as .bt and the world as
// the project's YAML world file (a starting point for scenarios of one's own: add people or
// events to an SDF world). Exit codes: 0 ok, 1 export failed, 2 bad input.

#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>

#include "ToolMain.h"
#include "hire/core/GridSize.h"
#include "hire/episode/Episode.h"
#include "hire/sim/GroundTruth.h"
#include "hire/sim/WorldLoader.h"
#include "hire/sim/YamlWorld.h"

namespace
{
    nlohmann::ordered_json toJson(const hire::Vec3 &v)
    {
        return nlohmann::ordered_json::array({v.x(), v.y(), v.z()});
    }
}  // namespace

int main(int argc, char **argv)
{
    CLI::App app{"Summarise a HIRE simulator world as JSON (built-in name, .world, .bt or .yaml)"};
    std::string spec, exportPath, exportYaml, mapPath;
    hire::sim::WorldOptions opt;
    hire::sim::GroundTruthParams gt;
    std::vector<double> start, size;
    app.add_option("world", spec, "corridor | office | maze | file.world | file.bt | file.yaml")
        ->required();
    app.add_option("--seed", opt.seed, "seed of the procedural worlds")
        ->check(CLI::Range(std::int64_t(0),
                           std::int64_t(2147483647)));  // before the conversion, which wraps -1
    app.add_option("--start", start, "take-off position X,Y,Z (m)")->delimiter(',')->expected(3);
    app.add_option("--size", size, "procedural world size X,Y,HEIGHT (m)")
        ->delimiter(',')
        ->expected(3);
    app.add_option("--takeoff-height", opt.takeoffHeight, "take-off height (m)");
    app.add_option("--resolution", gt.resolution, "ground-truth voxel size (m)");
    app.add_option("--model-path", opt.modelPaths,
                   "folder searched first for model:// meshes (repeatable; then "
                   "GAZEBO_MODEL_PATH, SDF_PATH, <world dir>/../models)");
    app.add_flag("!--unknown-free", opt.unknownIsObstacle,
                 "OctoMap worlds: unknown voxels are free");
    app.add_option("--map", mapPath,
                   "an explored map (.bt, e.g. an episode's map.bt): print its coverage");
    bool reference = false;
    app.add_flag("--reference", reference,
                 "print the known-map reference tour of summary.json's reference_length_m");
    app.add_option("--export-bt", exportPath, "write the ground truth as an OctoMap .bt file");
    app.add_option("--export-yaml", exportYaml,
                   "write the world as a YAML world file (not for .bt worlds)");
    app.add_option("--max-grid-voxels", gt.maxVoxels,
                   "largest ground-truth grid (voxels over the bounds) accepted")
        ->capture_default_str();
    return hire::tools::runTool(
        "hire_world", app, argc, argv,
        [&]
        {
            if (!start.empty())
                opt.start = hire::Vec3(start[0], start[1], start[2]);
            if (!size.empty())
                opt.size = hire::Vec3(size[0], size[1], size[2]);
            const hire::sim::World world = hire::sim::loadWorld(spec, opt);
            if (!world.startNote.empty())
                std::cerr << "hire_world: note: " << world.startNote << "\n";
            for (const std::string &note : world.notes)
                std::cerr << "hire_world: note: " << note << "\n";
            hire::requireGridWithin(world.bounds, gt.resolution, gt.maxVoxels,
                                    "world '" + spec + "'", "--max-grid-voxels");
            hire::sim::GroundTruth truth(world, gt);
            // The robot of the default episode configuration (box, planning margin, floor
            // clearance, camera range), as summary.json's viewable figures use it.
            truth.computeRobotReach(
                world.start, hire::episode::robotReach(world, hire::episode::EpisodeConfig()));

            nlohmann::ordered_json j;
            j["name"] = world.name;
            j["world"] = spec;
            j["seed"] = opt.seed;
            j["bounds"] = {{"min", toJson(world.bounds.min())},
                           {"max", toJson(world.bounds.max())}};
            j["start"] = {{"position", toJson(world.start)},
                          {"yaw", world.startYaw},
                          {"note", world.startNote}};
            j["floor"] = world.floor;
            j["ground_truth_octree"] = bool(world.groundTruth);
            j["counts"] = {
                {"boxes", world.boxes.size()},   {"cylinders", world.cylinders.size()},
                {"meshes", world.meshes.size()}, {"mesh_triangles", world.triangleCount()},
                {"people", world.people.size()}, {"events", world.events.size()}};
            j["notes"] = world.notes;
            nlohmann::ordered_json speeds = nlohmann::ordered_json::array();
            for (const auto &p : world.people)
                speeds.push_back(p.speed);
            j["people_speeds_mps"] = speeds;
            j["reachable"] = {{"resolution_m", truth.resolution()},
                              {"free_volume_m3", truth.reachableVolume()},
                              {"voxels", truth.reachableCount()},
                              {"occupied_voxels", truth.occupiedCount()},
                              {"viewable_volume_m3", truth.viewableVolume()},
                              {"box_centre_voxels", truth.boxReachableCount()}};
            if (reference)
            {
                const auto t0 = std::chrono::steady_clock::now();
                const hire::sim::ReferenceTour tour(
                    truth, world.start,
                    hire::episode::referenceTour(hire::episode::EpisodeConfig()));
                const double seconds =
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
                nlohmann::ordered_json views = nlohmann::ordered_json::array();
                for (const auto &v : tour.views())
                    views.push_back({{"position", toJson(v.position)}, {"yaw", v.yaw}});
                j["reference_tour"] = {{"length_m", tour.length()},
                                       {"coverage", tour.coverage()},
                                       {"candidates", tour.candidateCount()},
                                       {"time_s", seconds},
                                       {"views", views}};
            }
            if (!mapPath.empty())
            {
                hire::MapParams mp;
                mp.bounds = world.bounds;
                mp.resolution = truth.resolution();
                mp.distanceField = false;
                const auto map = hire::OccupancyMap::load(mapPath, mp);
                // Where the mission fell short: the largest unseen viewable regions.
                nlohmann::ordered_json unseen = nlohmann::ordered_json::array();
                const double voxel = std::pow(truth.resolution(), 3);
                for (const auto &r : truth.unseenViewableRegions(*map, 10))
                    unseen.push_back({{"volume_m3", double(r.voxels) * voxel},
                                      {"centroid", toJson(r.centroid)},
                                      {"min", toJson(r.bounds.min())},
                                      {"max", toJson(r.bounds.max())}});
                j["map"] = {{"file", mapPath},
                            {"coverage", truth.coverage(*map)},
                            {"coverage_viewable", truth.viewableCoverage(*map)},
                            {"false_free_voxels", truth.falseFreeCount(*map)},
                            {"unseen_viewable_regions", unseen}};
            }
            if (!exportPath.empty())
            {
                if (!truth.exportBt(exportPath))
                {
                    std::cerr << "hire_world: cannot write '" << exportPath << "'\n";
                    return 1;
                }
                j["exported_bt"] = exportPath;
            }
            if (!exportYaml.empty())
            {
                hire::sim::saveYamlWorld(world, exportYaml);
                j["exported_yaml"] = exportYaml;
            }
            std::cout << j.dump(2) << "\n";
            return 0;
        });
}
