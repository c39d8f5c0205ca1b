#ifndef HIRE_SIM_WORLD_H
#define HIRE_SIM_WORLD_H

#include <memory>
#include <string>
#include <vector>

#include "hire/core/DynamicObstacle.h"
#include "hire/core/Types.h"

namespace octomap
{
    class OcTree;
}

namespace hire::sim
{
    class StaticScene;   // hire/sim/StaticScene.h
    struct SceneParams;  // hire/sim/StaticScene.h
    namespace detail
    {
        class SceneCache;  // src/sim/WorldGeometry.cpp
    }

    /// A static box with an arbitrary orientation (SDF walls are rotated about z).
    struct OrientedBox
    {
        std::string name;
        Vec3 center{Vec3::Zero()};
        Vec3 size{Vec3::Ones()};                                ///< full edge lengths (m)
        Eigen::Matrix3d rotation{Eigen::Matrix3d::Identity()};  ///< world_R_box
    };

    /// A static upright cylinder (axis along world z).
    struct Cylinder
    {
        std::string name;
        Vec3 center{Vec3::Zero()};
        double radius{0.5};
        double height{1.0};
    };

    /// A triangle of a static mesh surface (world frame, metres).
    struct Triangle
    {
        Vec3 a{Vec3::Zero()}, b{Vec3::Zero()}, c{Vec3::Zero()};
    };

    /// A static triangle mesh (an SDF collision `<mesh>`, docs/worlds.md): a surface, not a solid
    /// (docs/worlds.md, "Meshes"). Events do not move meshes.
    struct TriangleMesh
    {
        std::string name;                 ///< model/link/collision
        std::string file;                 ///< the mesh file it was read from
        std::vector<Triangle> triangles;  ///< world frame, pose and scale applied
    };

    /// A walking person: a box moving back and forth along waypoints at constant speed, turning
    /// at the ends (the authors' libobstaclePathPlugin.so behaviour).
    struct Person
    {
        std::string name;
        std::vector<Vec3> waypoints;  ///< ground-level points; the box stands on them (z = bottom)
        double speed{0.5};            ///< m/s
        Vec3 size{0.5, 0.5, 1.8};

        /// Centre of the person's box at simulated time t (ping-pong along the polyline).
        Vec3 positionAt(double t) const;
        /// Velocity at time t.
        Vec3 velocityAt(double t) const;
        /// Axis-aligned box occupied at time t.
        Box3 boxAt(double t) const;
    };

    /// A scheduled change of the static world (the paper's "moving tables").
    struct WorldEvent
    {
        enum class Kind
        {
            Move,   ///< box named `target` moves to `box` (its pose and size)
            Add,    ///< `box` appears
            Remove  ///< box named `target` disappears
        };
        double time{0.0};
        Kind kind{Kind::Move};
        std::string target;
        OrientedBox box;
    };

    /// Ground truth of a simulated environment. Static geometry = boxes + cylinders + mesh
    /// surfaces + optional ground-truth octree + a floor at z = 0 when `floor` is set; events
    /// change boxes over time.
    class World
    {
    public:
        std::string name;
        Box3 bounds;          ///< exploration bounds (m)
        Vec3 start{0, 0, 1};  ///< take-off pose position
        double startYaw{0.0};
        /// Why the start differs from the requested one (empty when it was free); tools print it.
        std::string startNote;
        /// What the loader accepted in a form of its own or skipped (degenerate geometry);
        /// tools print them.
        std::vector<std::string> notes;
        bool floor{true};
        std::vector<OrientedBox> boxes;
        std::vector<Cylinder> cylinders;
        std::vector<TriangleMesh> meshes;
        std::shared_ptr<const octomap::OcTree> groundTruth;  ///< may be null
        bool unknownIsObstacle{true};  ///< for groundTruth: unknown voxels are obstacles
        std::vector<Person> people;
        std::vector<WorldEvent> events;

        /// The static boxes as they are at time t (events with time <= t applied).
        std::vector<OrientedBox> boxesAt(double t) const;

        /// Triangles of all meshes.
        std::size_t triangleCount() const;

        /// True when point p is inside static geometry at time t (on a mesh triangle, for
        /// meshes: they are surfaces).
        bool isOccupied(const Vec3 &p, double t) const;

        /// Distance along the unit ray from origin to the first static surface or (when
        /// includePeople) person at time t; returns +infinity when nothing is hit within maxRange.
        double raycast(const Vec3 &origin, const Vec3 &dir, double maxRange, double t,
                       bool includePeople) const;

        /// True when an axis-aligned box (center, half extents) intersects static geometry at t.
        bool collidesStatic(const Vec3 &center, const Vec3 &halfExtents, double t) const;

        /// The people as a detector with perfect perception would report them at time t.
        DynamicObstacles peopleAt(double t) const;

        /// Distance from an axis-aligned box (center, half extents) to static geometry at time t
        /// (0 when colliding); +infinity when nothing is within maxDistance (may be +infinity).
        double distanceStatic(const Vec3 &center, const Vec3 &halfExtents, double t,
                              double maxDistance) const;

        /// The static geometry in force at time t with its acceleration structures (one
        /// immutable scene per event epoch, shared by every query until the next event).
        std::shared_ptr<const StaticScene> sceneAt(double t) const;

        /// Builds the acceleration structures of every event epoch from the current members
        /// (default SceneParams when none are given). Queries build them lazily when needed and
        /// rebuild by themselves when a container is replaced, grows or shrinks, or when
        /// groundTruth, floor or unknownIsObstacle change; after editing a box, cylinder, mesh or
        /// event IN PLACE, call prepare() again. Not to be called concurrently with queries;
        /// the queries themselves are thread-safe. Throws InvalidInput for bad geometry or an
        /// event naming an unknown box, leaving the previous structures in place.
        void prepare();
        void prepare(const SceneParams &params);

    private:
        /// Owner of the acceleration structures; a copied World starts with an empty cache and
        /// builds its own on first use.
        class SceneCacheHandle
        {
        public:
            SceneCacheHandle();
            ~SceneCacheHandle();
            SceneCacheHandle(const SceneCacheHandle &other);
            SceneCacheHandle &operator=(const SceneCacheHandle &other);
            detail::SceneCache &get() const { return *cache_; }

        private:
            std::unique_ptr<detail::SceneCache> cache_;
        };
        SceneCacheHandle cache_;
        const StaticScene &scene(double t) const;
    };
}  // namespace hire::sim

#endif
