// One state validity check and one 1.5 m motion check of the robot box (0.5 x 0.5 x 0.3 m) on a
// 20 x 10 x 3 m map at 0.1 m, and the same box check through FCL (box vs fcl::OcTree), the
// alternative the validity checker's design was measured against.
#include <benchmark/benchmark.h>
#include <fcl/fcl.h>
#include <octomap/OcTree.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <random>

#include "hire/spaces/PositionYawStateSpace.h"
#include "hire/validity/OctomapValidity.h"

using namespace hire;
using spaces::PositionYawStateSpace;

namespace
{
    struct Scene
    {
        Scene()
        {
            MapParams p;
            p.bounds = Box3(Vec3(0, 0, 0), Vec3(20, 10, 3));
            map = std::make_shared<OccupancyMap>(p);
            map->setBox(Box3(Vec3(0, 0, 0), Vec3(15, 10, 3)), VoxelState::Free);  // x > 15 unknown
            std::mt19937_64 rng(3);
            std::uniform_real_distribution<double> ux(1, 14), uy(1, 9);
            for (int i = 0; i < 25; ++i)  // pillars
            {
                const Vec3 c(ux(rng), uy(rng), 1.5);
                map->setBox(Box3(c - Vec3(0.3, 0.3, 1.5), c + Vec3(0.3, 0.3, 1.5)),
                            VoxelState::Occupied);
            }
            space = std::make_shared<PositionYawStateSpace>(p.bounds);
            si = std::make_shared<ompl::base::SpaceInformation>(space);
            validity::installOctomapValidity(si, map);
            si->setup();
            std::uniform_real_distribution<double> qx(0.5, 19.5), qy(0.5, 9.5), qz(0.5, 2.5),
                dir(-1, 1);
            for (int i = 0; i < 4096; ++i)
            {
                const Vec3 a(qx(rng), qy(rng), qz(rng));
                Vec3 d(dir(rng), dir(rng), 0.2 * dir(rng));
                queries.emplace_back(a, a + 1.5 * d.normalized());
            }
        }
        std::shared_ptr<OccupancyMap> map;
        std::shared_ptr<PositionYawStateSpace> space;
        ompl::base::SpaceInformationPtr si;
        std::vector<std::pair<Vec3, Vec3>> queries;
    };

    Scene &scene()
    {
        static Scene s;
        return s;
    }
}  // namespace

static void BM_StateValidity(benchmark::State &st)
{
    Scene &s = scene();
    ompl::base::ScopedState<PositionYawStateSpace> q(s.si);
    std::size_t i = 0;
    for (auto _ : st)
    {
        PositionYawStateSpace::set(q.get(), s.queries[i++ & 4095].first, 0.0);
        benchmark::DoNotOptimize(s.si->isValid(q.get()));
    }
}
BENCHMARK(BM_StateValidity);

static void BM_MotionCheck1p5m(benchmark::State &st)
{
    Scene &s = scene();
    ompl::base::ScopedState<PositionYawStateSpace> a(s.si), b(s.si);
    std::size_t i = 0;
    for (auto _ : st)
    {
        const auto &q = s.queries[i++ & 4095];
        PositionYawStateSpace::set(a.get(), q.first, 0.0);
        PositionYawStateSpace::set(b.get(), q.second, 0.0);
        benchmark::DoNotOptimize(s.si->checkMotion(a.get(), b.get()));
    }
}
BENCHMARK(BM_MotionCheck1p5m);

static void BM_FclBoxVsOcTree(benchmark::State &st)
{
    Scene &s = scene();
    // fcl::OcTree only knows occupied vs not: unknown space cannot block (a policy it can't
    // express).
    auto tree =
        std::shared_ptr<const octomap::OcTree>(&s.map->octree(), [](const octomap::OcTree *) {});
    auto treeGeom = std::make_shared<fcl::OcTree<double>>(tree);
    fcl::CollisionObject<double> treeObj(treeGeom);
    auto box = std::make_shared<fcl::Box<double>>(0.5, 0.5, 0.3);
    fcl::CollisionObject<double> boxObj(box);
    std::size_t i = 0;
    for (auto _ : st)
    {
        boxObj.setTranslation(s.queries[i++ & 4095].first);
        boxObj.computeAABB();
        fcl::CollisionRequest<double> req;
        fcl::CollisionResult<double> res;
        benchmark::DoNotOptimize(fcl::collide(&boxObj, &treeObj, req, res));
    }
}
BENCHMARK(BM_FclBoxVsOcTree);

BENCHMARK_MAIN();
