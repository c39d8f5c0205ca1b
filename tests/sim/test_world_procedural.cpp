#define BOOST_TEST_MODULE WorldProcedural
#include <boost/test/unit_test.hpp>

#include <cmath>

#include "hire/sim/GroundTruth.h"
#include "hire/sim/ProceduralWorlds.h"

using hire::Vec3;
using hire::sim::GroundTruth;
using hire::sim::World;

namespace
{
    World load(const std::string &name, std::uint64_t seed)
    {
        hire::sim::WorldOptions opt;
        opt.seed = seed;
        return hire::sim::loadWorld(name, opt);
    }

    bool sameGeometry(const World &a, const World &b)
    {
        if (a.boxes.size() != b.boxes.size())
            return false;
        for (std::size_t i = 0; i < a.boxes.size(); ++i)
            if (a.boxes[i].name != b.boxes[i].name || a.boxes[i].center != b.boxes[i].center ||
                a.boxes[i].size != b.boxes[i].size || a.boxes[i].rotation != b.boxes[i].rotation)
                return false;
        return a.start == b.start && a.bounds.min() == b.bounds.min() &&
               a.bounds.max() == b.bounds.max();
    }

    /// Every free voxel of the layer at take-off height is reachable, and no reachable voxel
    /// lies on the grid's outer ring (the outer walls enclose the bounds).
    void checkConnectedAndEnclosed(const World &w)
    {
        const GroundTruth gt(w);
        const Eigen::Vector3i n = gt.gridSize();
        Eigen::Vector3i s;
        BOOST_REQUIRE(gt.toIndex(w.start, s));
        const int z = s.z();
        std::size_t free = 0, unreachable = 0, onRing = 0;
        for (int y = 0; y < n.y(); ++y)
            for (int x = 0; x < n.x(); ++x)
            {
                const Vec3 c = gt.voxelCenter(Eigen::Vector3i(x, y, z));
                if (gt.isOccupied(c))
                    continue;
                ++free;
                unreachable += !gt.isReachable(c);
                onRing +=
                    gt.isReachable(c) && (x == 0 || y == 0 || x == n.x() - 1 || y == n.y() - 1);
            }
        BOOST_TEST(free > 0u);
        BOOST_TEST(unreachable == 0u,
                   w.name << ": " << unreachable << " of " << free << " free voxels unreachable");
        BOOST_TEST(onRing == 0u, w.name << ": reachable voxels on the boundary");
        // The obstacles take space: the reachable volume is well below the bounds' volume.
        BOOST_TEST(gt.reachableVolume() < 0.97 * w.bounds.volume());
        BOOST_TEST(gt.reachableVolume() > 0.3 * w.bounds.volume());
    }
}  // namespace

BOOST_AUTO_TEST_CASE(connected_for_several_seeds)
{
    for (const std::string name : {"corridor", "office", "maze"})
        for (const std::uint64_t seed : {1u, 2u, 77u})
            BOOST_TEST_CONTEXT(name << " seed " << seed)
            {
                const World w = load(name, seed);
                BOOST_TEST(w.startNote.empty(), w.startNote);
                checkConnectedAndEnclosed(w);
            }
}

BOOST_AUTO_TEST_CASE(deterministic_by_seed)
{
    for (const std::string name : {"corridor", "office", "maze"})
        BOOST_TEST_CONTEXT(name)
        {
            BOOST_TEST(sameGeometry(load(name, 5), load(name, 5)));
            BOOST_TEST(!sameGeometry(load(name, 5), load(name, 6)));
        }
}

BOOST_AUTO_TEST_CASE(default_scales_and_size_override)
{
    const World corridor = load("corridor", 1), office = load("office", 1), maze = load("maze", 1);
    BOOST_TEST((corridor.bounds.sizes() - Vec3(40, 5, 2.5)).norm() < 1e-12);
    BOOST_TEST((office.bounds.sizes() - Vec3(30, 20, 2.5)).norm() < 1e-12);
    BOOST_TEST((maze.bounds.sizes() - Vec3(40, 40, 2.5)).norm() < 1e-12);
    hire::sim::WorldOptions opt;
    opt.size = Vec3(12, 9, 3);
    for (const std::string name : {"corridor", "office", "maze"})
    {
        const World w = hire::sim::loadWorld(name, opt);
        BOOST_TEST((w.bounds.sizes() - Vec3(12, 9, 3)).norm() < 1e-12);
        BOOST_TEST(w.start.z() == 1.0);
        checkConnectedAndEnclosed(w);
    }
    opt.size = Vec3(1, 1, 1);  // below every generator's minimum
    for (const std::string name : {"corridor", "office", "maze"})
        BOOST_CHECK_THROW(hire::sim::loadWorld(name, opt), hire::InvalidInput);
}

// The corridor resembles the shared one: about ten 1-1.8 m boxes on alternating sides, each
// leaving at least minPassage free beside it.
BOOST_AUTO_TEST_CASE(corridor_layout)
{
    const hire::sim::CorridorParams p;
    for (const std::uint64_t seed : {1u, 9u, 31u})
    {
        const World w = hire::sim::makeCorridorWorld(p, seed);
        std::size_t boxes = 0;
        double lastSide = 0.0;
        for (const auto &b : w.boxes)
        {
            if (b.name.rfind("box_", 0) != 0)
                continue;
            ++boxes;
            const double lo = b.center.y() - 0.5 * b.size.y(), hi = b.center.y() + 0.5 * b.size.y();
            const double inner = 0.5 * p.size.y() - p.wallThickness;
            BOOST_TEST(std::max(lo + inner, inner - hi) >= p.minPassage - 1e-9);
            BOOST_TEST(b.size.x() >= p.boxWidthMin - 1e-12);
            BOOST_TEST(b.size.x() <= p.boxWidthMax + 1e-12);
            const double side = b.center.y() > 0 ? 1.0 : -1.0;
            if (lastSide != 0.0)
                BOOST_TEST(side == -lastSide);
            lastSide = side;
        }
        BOOST_TEST(boxes >= 6u);
        BOOST_TEST(boxes <= 14u);
    }
}

// Office doors are at least 1.2 m wide: gaps between consecutive hall-wall pieces.
BOOST_AUTO_TEST_CASE(office_doors)
{
    const hire::sim::OfficeParams p;
    const World w = hire::sim::makeOfficeWorld(p, 3);
    for (const std::string side : {"north", "south"})
    {
        std::vector<std::pair<double, double>> pieces;
        for (const auto &b : w.boxes)
            if (b.name.rfind(side + "_hall_wall_", 0) == 0)
                pieces.emplace_back(b.center.x() - 0.5 * b.size.x(),
                                    b.center.x() + 0.5 * b.size.x());
        std::sort(pieces.begin(), pieces.end());
        BOOST_TEST(pieces.size() >= 4u);  // >= 3 rooms on each side of a 30 m hall
        for (std::size_t i = 1; i < pieces.size(); ++i)
            BOOST_TEST(pieces[i].first - pieces[i - 1].second >= 1.2 - 1e-9);
    }
    std::size_t furniture = 0;
    for (const auto &b : w.boxes)
        furniture += b.name.find("_furniture_") != std::string::npos;
    BOOST_TEST(furniture >= 4u);
}

BOOST_AUTO_TEST_CASE(bad_parameters)
{
    hire::sim::MazeParams maze;
    maze.cellSize = 2.0;  // passages would be 1.8 m < 2 m
    BOOST_CHECK_THROW(hire::sim::makeMazeWorld(maze, 1), hire::InvalidInput);
    hire::sim::OfficeParams office;
    office.doorWidth = 1.0;
    BOOST_CHECK_THROW(hire::sim::makeOfficeWorld(office, 1), hire::InvalidInput);
    hire::sim::CorridorParams corridor;
    corridor.minPassage = std::nan("");
    BOOST_CHECK_THROW(hire::sim::makeCorridorWorld(corridor, 1), hire::InvalidInput);
    BOOST_CHECK_THROW(hire::sim::makeBuiltinWorld("forest"), hire::InvalidInput);
}
