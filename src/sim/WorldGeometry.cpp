// Geometry queries of the simulator's ground truth (World.h): event epochs, their cached
// acceleration structures, rays, point and box queries. The simulator stands in
// for Gazebo, so every sensor reading and every collision count in the benchmarks comes from here.

#include <octomap/OcTree.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <mutex>
#include <numeric>

#include "hire/sim/StaticScene.h"
#include "hire/sim/World.h"

namespace hire::sim
{
    namespace detail
    {
        /// What the lazily built structures depend on; a mismatch triggers a rebuild.
        struct SceneSignature
        {
            const void *boxes{nullptr};
            std::size_t boxCount{0};
            const void *cylinders{nullptr};
            std::size_t cylinderCount{0};
            const void *meshes{nullptr};
            std::size_t meshCount{0};
            const void *events{nullptr};
            std::size_t eventCount{0};
            const void *groundTruth{nullptr};
            bool floor{true};
            bool unknownIsObstacle{true};

            bool operator==(const SceneSignature &o) const
            {
                return boxes == o.boxes && boxCount == o.boxCount && cylinders == o.cylinders &&
                       cylinderCount == o.cylinderCount && meshes == o.meshes &&
                       meshCount == o.meshCount && events == o.events &&
                       eventCount == o.eventCount && groundTruth == o.groundTruth &&
                       floor == o.floor && unknownIsObstacle == o.unknownIsObstacle;
            }
        };

        /// The scenes of all event epochs: epoch k has the first k events (in time order) applied.
        struct SceneSet
        {
            SceneSignature signature;
            std::vector<double> eventTimes;  ///< sorted
            std::vector<std::shared_ptr<const StaticScene>> epochs;

            const std::shared_ptr<const StaticScene> &at(double t) const
            {
                const auto k =
                    std::upper_bound(eventTimes.begin(), eventTimes.end(), t) - eventTimes.begin();
                return epochs[std::size_t(k)];
            }
        };

        /// Lock-free reads of the current SceneSet; rebuilds under a mutex. Replaced sets are
        /// retired, not freed, so references handed out by concurrent readers stay valid.
        class SceneCache
        {
        public:
            std::mutex mutex;
            std::atomic<const SceneSet *> current{nullptr};
            std::vector<std::unique_ptr<const SceneSet>> owned;
            std::unique_ptr<SceneParams> params;
        };
    }  // namespace detail

    namespace
    {
        detail::SceneSignature signatureOf(const World &w)
        {
            detail::SceneSignature s;
            s.boxes = w.boxes.data();
            s.boxCount = w.boxes.size();
            s.cylinders = w.cylinders.data();
            s.cylinderCount = w.cylinders.size();
            s.meshes = w.meshes.data();
            s.meshCount = w.meshes.size();
            s.events = w.events.data();
            s.eventCount = w.events.size();
            s.groundTruth = w.groundTruth.get();
            s.floor = w.floor;
            s.unknownIsObstacle = w.unknownIsObstacle;
            return s;
        }

        std::string eventLabel(std::size_t i, const WorldEvent &e)
        {
            return "world event " + std::to_string(i) + " (t = " + std::to_string(e.time) + ")";
        }

        /// Applies one event to a box list (WorldEvent semantics: the first box with the target
        /// name is moved or removed).
        void applyEvent(std::vector<OrientedBox> &boxes, std::size_t i, const WorldEvent &e)
        {
            if (e.kind == WorldEvent::Kind::Add)
            {
                boxes.push_back(e.box);
                return;
            }
            const auto it = std::find_if(boxes.begin(), boxes.end(),
                                         [&](const OrientedBox &b) { return b.name == e.target; });
            if (it == boxes.end())
                throw InvalidInput(eventLabel(i, e) + " names box '" + e.target +
                                   "', which does not exist at that time");
            if (e.kind == WorldEvent::Kind::Remove)
                boxes.erase(it);
            else
            {
                it->center = e.box.center;
                it->size = e.box.size;
                it->rotation = e.box.rotation;
            }
        }

        std::unique_ptr<const detail::SceneSet> buildScenes(const World &w,
                                                            const SceneParams &params)
        {
            params.validate();
            auto set = std::make_unique<detail::SceneSet>();
            set->signature = signatureOf(w);
            std::vector<std::size_t> order(w.events.size());
            std::iota(order.begin(), order.end(), std::size_t(0));
            for (std::size_t i = 0; i < w.events.size(); ++i)
                if (!std::isfinite(w.events[i].time))
                    throw InvalidInput(eventLabel(i, w.events[i]) + " time must be finite");
            std::stable_sort(order.begin(), order.end(),
                             [&](std::size_t a, std::size_t b)
                             { return w.events[a].time < w.events[b].time; });
            std::shared_ptr<const VoxelObstacleGrid> voxels;
            if (w.groundTruth)
                voxels = std::make_shared<const VoxelObstacleGrid>(
                    *w.groundTruth, w.unknownIsObstacle, params.maxVoxelCells);
            // Events move boxes only: one triangle list serves every epoch.
            std::shared_ptr<std::vector<Triangle>> triangles;
            if (!w.meshes.empty())
            {
                triangles = std::make_shared<std::vector<Triangle>>();
                triangles->reserve(w.triangleCount());
                for (const TriangleMesh &m : w.meshes)
                    triangles->insert(triangles->end(), m.triangles.begin(), m.triangles.end());
            }
            std::vector<OrientedBox> boxes = w.boxes;
            set->epochs.push_back(std::make_shared<const StaticScene>(boxes, w.cylinders, w.floor,
                                                                      voxels, params, triangles));
            for (const std::size_t i : order)
            {
                applyEvent(boxes, i, w.events[i]);
                set->eventTimes.push_back(w.events[i].time);
                set->epochs.push_back(std::make_shared<const StaticScene>(
                    boxes, w.cylinders, w.floor, voxels, params, triangles));
            }
            return set;
        }

        const detail::SceneSet &currentScenes(const World &w, detail::SceneCache &cache)
        {
            const detail::SceneSignature sig = signatureOf(w);
            const detail::SceneSet *set = cache.current.load(std::memory_order_acquire);
            if (set && set->signature == sig)
                return *set;
            std::lock_guard<std::mutex> lock(cache.mutex);
            set = cache.current.load(std::memory_order_acquire);
            if (set && set->signature == sig)
                return *set;
            cache.owned.push_back(buildScenes(w, cache.params ? *cache.params : SceneParams()));
            cache.current.store(cache.owned.back().get(), std::memory_order_release);
            return *cache.owned.back();
        }

        void requireTime(double t)
        {
            if (!std::isfinite(t))
                throw InvalidInput("simulated time must be finite");
        }

        Box3 robotBox(const Vec3 &center, const Vec3 &halfExtents)
        {
            requireFinite(center, "box centre");
            requireFinite(halfExtents, "box half extents");
            if (!(halfExtents.array() >= 0.0).all())
                throw InvalidInput("box half extents must be non-negative");
            return Box3(center - halfExtents, center + halfExtents);
        }
    }  // namespace

    World::SceneCacheHandle::SceneCacheHandle() : cache_(std::make_unique<detail::SceneCache>()) {}
    World::SceneCacheHandle::~SceneCacheHandle() = default;
    World::SceneCacheHandle::SceneCacheHandle(const SceneCacheHandle &)
        : cache_(std::make_unique<detail::SceneCache>())
    {
    }
    World::SceneCacheHandle &World::SceneCacheHandle::operator=(const SceneCacheHandle &other)
    {
        if (this != &other)
            cache_ = std::make_unique<detail::SceneCache>();
        return *this;
    }

    void World::prepare()
    {
        prepare(cache_.get().params ? *cache_.get().params : SceneParams());
    }

    void World::prepare(const SceneParams &params)
    {
        detail::SceneCache &cache = cache_.get();
        std::lock_guard<std::mutex> lock(cache.mutex);
        auto set = buildScenes(*this, params);  // throws before anything changes
        cache.params = std::make_unique<SceneParams>(params);
        // No query runs concurrently with prepare(), so the sets retired by lazy rebuilds
        // (kept alive for concurrent readers until now) can go.
        cache.current.store(nullptr, std::memory_order_release);
        cache.owned.clear();
        cache.owned.push_back(std::move(set));
        cache.current.store(cache.owned.back().get(), std::memory_order_release);
    }

    const StaticScene &World::scene(double t) const
    {
        requireTime(t);
        return *currentScenes(*this, cache_.get()).at(t);
    }

    std::shared_ptr<const StaticScene> World::sceneAt(double t) const
    {
        requireTime(t);
        return currentScenes(*this, cache_.get()).at(t);
    }

    std::size_t World::triangleCount() const
    {
        std::size_t n = 0;
        for (const TriangleMesh &m : meshes)
            n += m.triangles.size();
        return n;
    }

    std::vector<OrientedBox> World::boxesAt(double t) const
    {
        return scene(t).orientedBoxes();
    }

    bool World::isOccupied(const Vec3 &p, double t) const
    {
        requireFinite(p, "query point");
        return scene(t).isOccupied(p);
    }

    double World::raycast(const Vec3 &origin, const Vec3 &dir, double maxRange, double t,
                          bool includePeople) const
    {
        requireFinite(origin, "ray origin");
        requireFinite(dir, "ray direction");
        const double n = dir.norm();
        if (!(n > 0.0))
            throw InvalidInput("ray direction must be non-zero");
        if (!(maxRange >= 0.0))
            throw InvalidInput("ray maxRange must be >= 0, got " + std::to_string(maxRange));
        const Vec3 d = dir / n;
        double best = scene(t).raycast(origin, d, maxRange);
        if (includePeople)
            for (const Person &p : people)
            {
                double s;
                if (geom::rayAabb(origin, d, p.boxAt(t), s) && s <= maxRange)
                    best = std::min(best, s);
            }
        return best;
    }

    bool World::collidesStatic(const Vec3 &center, const Vec3 &halfExtents, double t) const
    {
        const Box3 box = robotBox(center, halfExtents);
        return scene(t).collides(box);
    }

    double World::distanceStatic(const Vec3 &center, const Vec3 &halfExtents, double t,
                                 double maxDistance) const
    {
        const Box3 box = robotBox(center, halfExtents);
        if (!(maxDistance >= 0.0))
            throw InvalidInput("maxDistance must be >= 0, got " + std::to_string(maxDistance));
        return scene(t).distance(box, maxDistance);
    }
}  // namespace hire::sim
