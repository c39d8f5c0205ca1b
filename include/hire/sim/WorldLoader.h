#ifndef HIRE_SIM_WORLD_LOADER_H
#define HIRE_SIM_WORLD_LOADER_H

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "hire/core/ParamTable.h"
#include "hire/sim/World.h"

namespace hire::sim
{
    /// How a world is loaded and where the UAV takes off (docs/worlds.md and README: `--world W`,
    /// `--seed N`, `--start X,Y,Z`).
    struct WorldOptions
    {
        /// Seed of the procedural generators (same seed -> identical geometry).
        std::uint64_t seed{1};
        /// Procedural worlds: (x, y, height) in metres replacing the generator's default size;
        /// every component finite and > 0 (the generators check their own minimum sizes).
        std::optional<Vec3> size;
        /// Take-off height (m) of the start pose, range (0, 20]. Default 1.0 m.
        double takeoffHeight{1.0};
        /// Overrides the world's own start position (still moved out of obstacles, see below).
        std::optional<Vec3> start;
        /// OctoMap worlds: unknown voxels are obstacles (true) or free space (false).
        bool unknownIsObstacle{true};
        /// Robot collision box (full edges, m), paper Table I: 0.5 x 0.5 x 0.3; each in (0, 5].
        Vec3 robotSize{0.5, 0.5, 0.3};
        /// Grid step (m) of the search for a free start, range (0, 1]. Default 0.1 m (map
        /// resolution).
        double startSearchStep{0.1};
        /// Farthest the start may be moved (m), range (0, 100]. Default 10 m.
        double startSearchRadius{10.0};
        /// SDF worlds: folders searched first for `model://NAME/...` meshes (`--model-path
        /// DIR`, repeatable); then GAZEBO_MODEL_PATH, SDF_PATH, `<world dir>/../models` and
        /// ~/.gazebo/models (MeshLoader.h modelSearchPath).
        std::vector<std::string> modelPaths;

        /// Throws InvalidInput naming the first bad field.
        void validate() const;
        /// Keys, ranges and meanings of the scalar fields (seed, size, start, robotSize excluded).
        static const ParamTable<WorldOptions> &table();
    };

    /**
     * The one entry point for worlds (README). spec is
     *  - a built-in name: `corridor`, `office`, `maze` (ProceduralWorlds.h; opt.seed, opt.size);
     *  - an SDFormat `.world`/`.sdf` file (SdfLoader.h);
     *  - an OctoMap `.bt` file used as ground truth (occupied voxels are obstacles, unknown ones
     *    too unless opt.unknownIsObstacle is false); bounds = the tree's metric bounds, start at
     *    the origin;
     *  - the project's YAML world file `.yaml`/`.yml` (YamlWorld.h, docs/worlds.md).
     * The start is then set by placeStart(). Throws InvalidInput naming the file and the problem
     * (missing file, malformed content, unknown built-in name, empty geometry or bounds).
     */
    World loadWorld(const std::string &spec, const WorldOptions &opt = WorldOptions());

    /// Loads an OctoMap `.bt` file as a ground-truth world (no floor: the tree holds it).
    World loadOctomapWorld(const std::string &path, const WorldOptions &opt = WorldOptions());

    /**
     * Sets the start pose (task §4): opt.start when given, else world.start. When the robot box
     * (opt.robotSize) at that point intersects static geometry at t = 0 or leaves world.bounds,
     * the start moves to the nearest free point of a grid of step opt.startSearchStep around it
     * (breadth-first over growing shells, the Euclidean-nearest free point wins) and
     * world.startNote says so; otherwise startNote is cleared. Throws InvalidInput when no free
     * point lies within opt.startSearchRadius (world left unchanged).
     */
    void placeStart(World &world, const WorldOptions &opt = WorldOptions());

    /// Largest world extent accepted on any axis (m): a loader's sanity bound, far above any
    /// indoor world (the paper's are tens of metres) and small enough that every grid built on a
    /// world (scene index, voxel grid, map) has cell counts that fit its integer types.
    constexpr double kMaxWorldExtent = 1e4;

    /// Throws InvalidInput("<what>: ...") unless the world has non-empty finite bounds no larger
    /// than kMaxWorldExtent on any axis and some static geometry (boxes, cylinders, meshes or a
    /// ground-truth octree).
    void requireNonEmpty(const World &world, const std::string &what);
}  // namespace hire::sim

#endif
