#ifndef HIRE_SIM_YAML_WORLD_H
#define HIRE_SIM_YAML_WORLD_H

#include <string>

#include "hire/sim/WorldLoader.h"

namespace hire::sim
{
    /**
     * The project's own world file (docs/worlds.md documents it with an example): name, bounds,
     * floor, start (+yaw), boxes (center, size, yaw), cylinders, people (waypoints, speed, size)
     * and events (time, move/add/remove, target, box). Unknown keys are errors naming the key.
     * A start given as [x, y] takes off at opt.takeoffHeight; without a start the bounds' centre
     * is used. Events are sorted by time (stable) and their targets checked. Throws InvalidInput
     * naming the source (`where`), the key and the problem. Without a `name` key the name stays
     * empty (loadYamlWorld then uses the file's stem).
     */
    World parseYamlWorld(const std::string &text, const std::string &where,
                         const WorldOptions &opt = WorldOptions());

    /// Reads the file and parses it (parseYamlWorld); a missing file throws InvalidInput.
    World loadYamlWorld(const std::string &path, const WorldOptions &opt = WorldOptions());

    /// The world in the same format (boxes must be rotated about z only: a world with a tilted
    /// box, a ground-truth octree, meshes or no geometry throws InvalidInput). Parsing the text
    /// gives the same world back.
    std::string toYaml(const World &world);

    /// Writes toYaml(world) to path; throws InvalidInput when the file cannot be written.
    void saveYamlWorld(const World &world, const std::string &path);
}  // namespace hire::sim

#endif
