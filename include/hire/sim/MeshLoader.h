#ifndef HIRE_SIM_MESH_LOADER_H
#define HIRE_SIM_MESH_LOADER_H

#include <string>
#include <vector>

#include "hire/sim/World.h"

namespace hire::sim
{
    /**
     * The folders searched for `model://NAME/...` URIs, in this order (docs/worlds.md):
     *  1. `extra` (WorldOptions::modelPaths: `--model-path DIR`, in the order given);
     *  2. the entries of the colon-separated GAZEBO_MODEL_PATH, then of SDF_PATH;
     *  3. `models/` next to the world file's folder (`<dir of world>/../models`), so that
     *     the worlds in `worlds/sdf/` find `worlds/models/` without any setup;
     *  4. `$HOME/.gazebo/models` (Gazebo's own default).
     * Empty entries are dropped; folders that do not exist are kept (the error lists them).
     */
    std::vector<std::string> modelSearchPath(const std::vector<std::string> &extra,
                                             const std::string &worldFile);

    /**
     * The file a mesh `<uri>` names: `model://NAME/REST` (and `package://NAME/REST`) is the
     * first `DIR/NAME/REST` that exists over searchPath; `file://PATH` and a plain PATH are
     * taken as they are when absolute, else relative to baseDir (the world file's folder).
     * Throws InvalidInput naming the URI (and, for model://, every folder searched) when no file
     * is found, or for a remote (http://, https://) URI.
     */
    std::string resolveMeshUri(const std::string &uri, const std::vector<std::string> &searchPath,
                               const std::string &baseDir);

    /**
     * The triangles of a mesh file in the file's own frame, through Assimp: COLLADA (.dae),
     * STL, OBJ and the other formats Assimp reads. Node transforms are applied and so is
     * COLLADA's `<unit meter>`; COLLADA's `<up_axis>` is ignored, as Gazebo ignores it (a Y_UP
     * model needs a rotation in its SDF pose there too). Points and lines are dropped, polygons
     * triangulated. Throws InvalidInput naming the file when Assimp cannot read it, crashes on
     * it (the import runs in a child process, runInChildProcess) or it holds no triangle.
     */
    std::vector<Triangle> readMeshFile(const std::string &path);
}  // namespace hire::sim

#endif
