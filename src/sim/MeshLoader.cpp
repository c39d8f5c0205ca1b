// Mesh files of SDF collisions through Assimp, and Gazebo's model:// search (docs/worlds.md).

#include "hire/sim/MeshLoader.h"

#include "hire/core/ChildProcess.h"

#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>

namespace hire::sim
{
    namespace fs = std::filesystem;

    namespace
    {
        void appendPathList(std::vector<std::string> &out, const char *variable)
        {
            const char *value = std::getenv(variable);
            if (!value)
                return;
            std::stringstream in(value);
            std::string entry;
            while (std::getline(in, entry, ':'))
                if (!entry.empty())
                    out.push_back(entry);
        }

        bool startsWith(const std::string &s, const std::string &prefix)
        {
            return s.rfind(prefix, 0) == 0;
        }

        bool isFile(const fs::path &p)
        {
            std::error_code ec;
            return fs::is_regular_file(p, ec);
        }

        void addNode(const aiScene &scene, const aiNode &node, const aiMatrix4x4 &parent,
                     std::vector<Triangle> &out)
        {
            const aiMatrix4x4 T = parent * node.mTransformation;
            for (unsigned m = 0; m < node.mNumMeshes; ++m)
            {
                const aiMesh &mesh = *scene.mMeshes[node.mMeshes[m]];
                for (unsigned f = 0; f < mesh.mNumFaces; ++f)
                {
                    const aiFace &face = mesh.mFaces[f];
                    if (face.mNumIndices != 3)
                        continue;  // points and lines (the sorting step removes most)
                    Vec3 v[3];
                    for (int k = 0; k < 3; ++k)
                    {
                        const aiVector3D p = T * mesh.mVertices[face.mIndices[k]];
                        v[k] = Vec3(p.x, p.y, p.z);
                    }
                    out.push_back(Triangle{v[0], v[1], v[2]});
                }
            }
            for (unsigned c = 0; c < node.mNumChildren; ++c)
                addNode(scene, *node.mChildren[c], T, out);
        }

        std::vector<Triangle> importTriangles(const std::string &path)
        {
            Assimp::Importer importer;
            // Gazebo ignores COLLADA's up axis (Assimp would turn a Z_UP file to Y_UP).
            importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
            importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE,
                                        aiPrimitiveType_POINT | aiPrimitiveType_LINE);
            const aiScene *scene =
                importer.ReadFile(path, aiProcess_Triangulate | aiProcess_SortByPType);
            if (!scene || !scene->mRootNode || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE))
                throw InvalidInput("mesh file '" + path +
                                   "' cannot be read: " + importer.GetErrorString());
            std::vector<Triangle> out;
            addNode(*scene, *scene->mRootNode, aiMatrix4x4(), out);
            if (out.empty())
                throw InvalidInput("mesh file '" + path + "' holds no triangle");
            for (const Triangle &t : out)
                if (!t.a.allFinite() || !t.b.allFinite() || !t.c.allFinite())
                    throw InvalidInput("mesh file '" + path + "' has a non-finite vertex");
            return out;
        }

        /// Triangles as their nine coordinates each, in the order a, b, c.
        std::string packTriangles(const std::vector<Triangle> &tris)
        {
            std::string out(tris.size() * 9 * sizeof(double), '\0');
            char *p = out.data();
            for (const Triangle &t : tris)
                for (const Vec3 *v : {&t.a, &t.b, &t.c})
                    for (int k = 0; k < 3; ++k, p += sizeof(double))
                        std::memcpy(p, &(*v)[k], sizeof(double));
            return out;
        }

        std::vector<Triangle> unpackTriangles(const std::string &bytes)
        {
            std::vector<Triangle> out(bytes.size() / (9 * sizeof(double)));
            const char *p = bytes.data();
            for (Triangle &t : out)
                for (Vec3 *v : {&t.a, &t.b, &t.c})
                    for (int k = 0; k < 3; ++k, p += sizeof(double))
                        std::memcpy(&(*v)[k], p, sizeof(double));
            return out;
        }
    }  // namespace

    std::vector<std::string> modelSearchPath(const std::vector<std::string> &extra,
                                             const std::string &worldFile)
    {
        std::vector<std::string> out;
        for (const std::string &e : extra)
            if (!e.empty())
                out.push_back(e);
        appendPathList(out, "GAZEBO_MODEL_PATH");
        appendPathList(out, "SDF_PATH");
        if (!worldFile.empty())
            out.push_back((fs::absolute(fs::path(worldFile)).parent_path().parent_path() / "models")
                              .lexically_normal()
                              .string());
        if (const char *home = std::getenv("HOME"); home && *home)
            out.push_back((fs::path(home) / ".gazebo" / "models").string());
        return out;
    }

    std::string resolveMeshUri(const std::string &uri, const std::vector<std::string> &searchPath,
                               const std::string &baseDir)
    {
        for (const char *scheme : {"model://", "package://"})
            if (startsWith(uri, scheme))
            {
                const std::string rest = uri.substr(std::string(scheme).size());
                std::string searched;
                for (const std::string &dir : searchPath)
                {
                    const fs::path p = fs::path(dir) / rest;
                    if (isFile(p))
                        return p.string();
                    searched += (searched.empty() ? "" : ", ") + dir;
                }
                throw InvalidInput("mesh '" + uri + "' not found; searched " +
                                   (searched.empty() ? std::string("no folder") : searched) +
                                   " (add one with --model-path DIR or GAZEBO_MODEL_PATH)");
            }
        if (startsWith(uri, "http://") || startsWith(uri, "https://"))
            throw InvalidInput("mesh '" + uri + "': remote URIs are not supported");
        fs::path p = startsWith(uri, "file://") ? fs::path(uri.substr(7)) : fs::path(uri);
        if (p.is_relative())
            p = fs::path(baseDir) / p;
        if (!isFile(p))
            throw InvalidInput("mesh '" + uri + "' not found (looked for " + p.string() + ")");
        return p.string();
    }

    std::vector<Triangle> readMeshFile(const std::string &path)
    {
        // Assimp runs in a child process: its importers crash on some malformed files (a
        // COLLADA <float_array> without count), and a crash must be a refused file, not ours.
        const ChildResult r = runInChildProcess(
            [&]
            {
                try
                {
                    return packTriangles(importTriangles(path));
                }
                catch (const std::bad_alloc &)
                {
                    throw InvalidInput("mesh file '" + path + "' cannot be read: out of memory");
                }
            });
        switch (r.outcome)
        {
            case ChildOutcome::Returned:
                return unpackTriangles(r.bytes);
            case ChildOutcome::Threw:
                throw InvalidInput(r.bytes);
            case ChildOutcome::Crashed:
                break;
        }
        throw InvalidInput("mesh file '" + path + "' cannot be read: the importer (Assimp) " +
                           (r.signal ? "crashed on it (signal " + std::to_string(r.signal) + ")"
                                     : std::string("ended without an answer")));
    }
}  // namespace hire::sim
