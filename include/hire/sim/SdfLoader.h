#ifndef HIRE_SIM_SDF_LOADER_H
#define HIRE_SIM_SDF_LOADER_H

#include <string>

#include "hire/sim/WorldLoader.h"

namespace hire::sim
{
    /// What the SDF loader needs to know beyond the file (docs/worlds.md).
    struct SdfLoadParams
    {
        /// Person size when the model name has no `_X_Y_Z` suffix (the authors': 0.5 x 0.5 x
        /// 1.8 m); each component in (0, 10].
        Vec3 defaultPersonSize{0.5, 0.5, 1.8};
        /// Plugin file that marks a model as a walking person.
        std::string personPlugin{"libobstaclePathPlugin.so"};
    };

    /**
     * Loads a Gazebo world through SDFormat 12 (docs/worlds.md):
     *  - static geometry = the collisions of every model except people: boxes become oriented
     *    boxes (roll/pitch/yaw of the world pose), upright cylinders become cylinders; spheres,
     *    capsules, ellipsoids and tilted cylinders become their oriented bounding box; planes
     *    (ground_plane) are skipped (World::floor is set); meshes (`<uri>`, `<scale>`; COLLADA,
     *    STL, OBJ through Assimp, MeshLoader.h) become World::meshes, `model://` found over
     *    modelSearchPath(opt.modelPaths, path); heightmaps, polylines and `<submesh>` are
     *    rejected;
     *  - the world's `<state>` section is applied: its `<model><link><pose>` values are
     *    world-frame link poses that replace model x link (SDFormat's object model ignores them);
     *  - people = models carrying `<plugin filename="libobstaclePathPlugin.so">` with
     *    `<velocity>` and `<path><waypoint>x y z</waypoint>...`; size from the model name
     *    suffix `_X_Y_Z`, else params.defaultPersonSize;
     *  - bounds = bounding box of the static geometry in x, y and [0, tallest geometry] in z;
     *  - start = the origin at opt.takeoffHeight (not yet moved out of obstacles: loadWorld
     *    calls placeStart()).
     * Throws InvalidInput naming the file for a missing or malformed file, an unsupported
     * geometry, a mesh not found (naming its URI and the folders searched) or unreadable
     * (naming the mesh file), a bad plugin, or a world without static geometry.
     */
    World loadSdfWorld(const std::string &path, const WorldOptions &opt = WorldOptions(),
                       const SdfLoadParams &params = SdfLoadParams());
}  // namespace hire::sim

#endif
