#ifndef HIRE_PLANNERS_FRONTIER_FREE_SPACE_GRID_H
#define HIRE_PLANNERS_FRONTIER_FREE_SPACE_GRID_H

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/SpaceInformation.h>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "hire/core/ParamTable.h"
#include "hire/map/OccupancyMap.h"
#include "hire/spaces/PositionChecker.h"

namespace hire::planners
{
    /// Clearance of lattice paths (the authors' static clearance threshold).
    struct ClearanceParams
    {
        /// Cells closer than this to the bottom or top of the map bounds are invalid (m), [0, 5]:
        /// flight altitude limits, as exploration planners bound the UAV's height. The floor lies
        /// below the bounds, where neither the distance field nor the trajectory optimiser sees
        /// it; 0.5 m = the static clearance threshold keeps tracking overshoot off the floor.
        double heightMargin{0.5};
        /// Cells whose distance-field clearance is below this are invalid (m), [0, 5]: the
        /// trajectory optimiser's hard static margin (ExplorerParams::kStaticHardMargin = robot
        /// half width 0.25 m + 0.15 m) plus half a voxel, as the distance runs between voxel
        /// centres and a surface may lie half a voxel nearer. Waypoints then admit an optimised
        /// trajectory, and gaps narrower than about 0.9 m (e.g. 0.8 m behind the corridor's
        /// boxes, where tracking errors of 0.1 m already meant collisions) are not entered.
        double minClearance{0.45};
        /// Clearance wanted from mapped obstacles (m), [0, 5]: the trajectory optimiser's static
        /// threshold, 0.5 m. Clearance is the distance field at the cell (OccupancyMap::distance())
        /// or the distance to the map bounds (the floor lies beyond them), whichever is smaller.
        double clearance{0.5};
        /// A move into a cell with clearance d costs length * (1 + penalty * max(0, 1 - d /
        /// clearance)), [0, 100]: at 2 a path grazing an obstacle costs three times its length,
        /// so paths keep their distance where a detour is short. 0 = pure shortest paths.
        double penalty{2.0};
        void validate() const;  ///< throws InvalidInput naming the bad field
        static const ParamTable<ClearanceParams> &table();  ///< keys, ranges and meanings
    };

    /**
     * A lattice of robot positions over the map's dense grid, for shortest collision-free paths
     * through known free space (the path planner of the frontier baselines: Yamauchi 1997 plans on
     * its evidence grid; FUEL and TARE search a voxel grid or a roadmap built on it).
     *
     * Cell (i, j, k) sits at the centre of map voxel stride * (i, j, k) + stride / 2. A cell is
     * valid when si's state validity checker accepts the robot there (the robot box against the
     * map, with its unknown-space policy); validity is evaluated lazily and cached, so one grid
     * serves one planning iteration (the map must not change while it lives). Moves go to the 26
     * neighbours; a move is allowed when every cell of the lattice cube it spans is valid (for a
     * diagonal move, every corner of the cube). For an axis-aligned box checker with half extents
     * h >= (stride - 1) * resolution / 2 this proves the swept box free: the voxels the box touches
     * while its centre moves over the cube are exactly the union of those touched at its corners.
     * Paths are still verified with si->checkMotion before they are returned (shortcut()). Cells
     * must also respect ClearanceParams' height limits and minimum clearance, and moves into
     * cells short of the wanted clearance cost more.
     *
     * Not thread-safe (the validity cache is filled by const queries).
     */
    class FreeSpaceGrid
    {
    public:
        using Cell = std::uint32_t;
        static constexpr Cell kNone = std::numeric_limits<Cell>::max();

        /// stride in voxels, [1, 16]; throws InvalidInput otherwise. The map is read, not copied:
        /// it must outlive the grid and stay unchanged while the grid is used.
        FreeSpaceGrid(const ompl::base::SpaceInformationPtr &si, const OccupancyMap &map,
                      int stride, const ClearanceParams &cost = ClearanceParams());
        ~FreeSpaceGrid();
        FreeSpaceGrid(const FreeSpaceGrid &) = delete;
        FreeSpaceGrid &operator=(const FreeSpaceGrid &) = delete;

        Cell cellCount() const { return Cell(valid_.size()); }
        const Eigen::Vector3i &size() const { return size_; }
        double spacing() const { return spacing_; }
        int stride() const { return stride_; }  ///< in map voxels
        Vec3 center(Cell c) const;
        Eigen::Vector3i coords(Cell c) const;
        /// Cell of lattice coordinates, kNone outside the lattice.
        Cell cell(const Eigen::Vector3i &ijk) const;
        /// Lattice cell nearest to p (clamped into the lattice, and in height into the levels
        /// within heightLimits() where there are any; p must be finite).
        Cell nearestCell(const Vec3 &p) const;
        /// Heights (min, max) of valid cells' centres: heightBand() of the map and the space. The
        /// lattice itself spans the map's heights.
        std::pair<double, double> heightLimits() const { return {zMin_, zMax_}; }

        /// The robot may stand at the cell's centre: within the height limits, at least
        /// minClearance from mapped obstacles, the checker says valid and the cell is not
        /// blocked().
        bool valid(Cell c) const;
        /// Nearest valid cell to p whose centre is within radius, kNone if there is none.
        Cell nearestValid(const Vec3 &p, double radius) const;
        /// Nearest valid cell to p within radius that one checkMotion() from p reaches, kNone if
        /// there is none: where a search from p starts. The nearest valid cell may lie behind
        /// unknown voxels that the robot's own box just clears.
        Cell nearestEntry(const Vec3 &p, double radius) const;
        /// Cells whose centre lies within radius of p (valid or not).
        std::vector<Cell> cellsWithin(const Vec3 &p, double radius) const;
        /// Marks the cells whose centre is within radius of p invalid (e.g. people in the way),
        /// except keep (the robot's own cell); shortcut() keeps its segments out of the sphere.
        void block(const Vec3 &p, double radius, Cell keep = kNone);

        /// Clearance of the cell's centre, capped at ClearanceParams::clearance (m; cached).
        double clearance(Cell c) const;
        /// Cost factor of moving into cell c: 1 + penalty * max(0, 1 - clearance / wanted).
        double costFactor(Cell c) const
        {
            const float f = factor_[c];
            return f > 0.0f ? double(f) : computeCostFactor(c);
        }

        /// Calls f(neighbour, cost) for each allowed move out of the valid cell c; cost is the
        /// move's length times the neighbour's costFactor().
        template <typename F>
        void forEachMove(Cell c, F &&f) const
        {
            const std::uint32_t cached = masks_[c];
            const std::uint32_t mask = cached != kMaskUnknown ? cached : moveMask(c);
            for (std::size_t k = 0; k < moves_.size(); ++k)
                if ((mask >> k) & 1u)
                {
                    const Cell n = Cell(std::int64_t(c) + moves_[k].offset);
                    f(n, moves_[k].length * costFactor(n));
                }
        }

        /// Straight-line shortcuts of a polyline of valid positions: from each kept point, the
        /// farthest later point reachable by one si->checkMotion segment that keeps the clearance
        /// of the points it replaces (sampled at the map resolution) and stays out of the block()ed
        /// spheres is kept next; the result
        /// has every segment checked. Segments longer than maxSegment are then split evenly (the
        /// extra points lie on checked segments). Returns an empty vector when some consecutive
        /// pair of the input fails checkMotion (a checker the corner rule does not cover).
        std::vector<Vec3> shortcut(const std::vector<Vec3> &points, double maxSegment) const;

        /// si->checkMotion between two positions (yaw 0).
        bool checkMotion(const Vec3 &a, const Vec3 &b) const;

    private:
        struct Move
        {
            Eigen::Vector3i delta;
            std::vector<Eigen::Vector3i> corners;  ///< cube cells other than the origin
            std::int64_t offset;                   ///< linear index difference of delta
            double length;
        };
        static constexpr std::uint32_t kMaskUnknown = 1u << 31;

        /// Lattice indices (first, last) along axis whose cell centres lie in [a, b], clamped into
        /// the lattice (first > last: none).
        std::pair<int, int> indexRange(int axis, double a, double b) const;
        /// The valid cells whose centre is within radius of p, nearest first (ties by cell).
        std::vector<Cell> validByDistance(const Vec3 &p, double radius) const;
        /// Bit k set: moves_[k] is allowed out of c (0 for an invalid c); cached.
        std::uint32_t moveMask(Cell c) const;

        double computeCostFactor(Cell c) const;
        /// Clearance at p capped at the wanted one (m).
        double clearanceAt(const Vec3 &p) const;

        ompl::base::SpaceInformationPtr si_;
        const OccupancyMap *map_;
        ClearanceParams cost_;
        int stride_;
        double spacing_;
        Vec3 origin_;         ///< centre of cell (0, 0, 0)
        double zMin_, zMax_;  ///< height limits of valid cells
        Eigen::Vector3i size_;
        std::vector<Move> moves_;
        std::vector<std::pair<Vec3, double>> blocked_;  ///< spheres given to block()
        mutable std::vector<std::int8_t> valid_;        ///< -1 not evaluated, 0 invalid, 1 valid
        mutable std::vector<float> clearance_;          ///< < 0: not evaluated
        mutable std::vector<std::uint32_t> masks_;      ///< kMaskUnknown: not evaluated
        mutable std::vector<float> factor_;  ///< costFactor() of each cell; 0: not evaluated
        /// Fills valid_ and answers checkMotion(): a cache of the grid's, so written by const
        /// queries like the others.
        std::unique_ptr<spaces::PositionChecker> positions_;
    };

    /**
     * Dijkstra over a FreeSpaceGrid from one valid source cell: path costs through known free
     * space (lengths in m, weighted by ClearanceParams). Runs until every reachable cell is
     * settled, until all given targets are settled, or until the termination condition fires
     * (settled distances are exact in every case).
     */
    class GridSearch
    {
    public:
        /// Returns false when ptc fired before the search finished.
        bool run(const FreeSpaceGrid &grid, FreeSpaceGrid::Cell source,
                 const ompl::base::PlannerTerminationCondition &ptc,
                 const std::vector<FreeSpaceGrid::Cell> &targets = {});

        FreeSpaceGrid::Cell source() const { return source_; }
        /// Path cost to c (m, clearance-weighted), infinity when c was not settled.
        double distance(FreeSpaceGrid::Cell c) const
        {
            return settled_.empty() || !settled_[c] ? kInfinity : double(dist_[c]);
        }
        /// Cells source..target (empty when target was not settled).
        std::vector<FreeSpaceGrid::Cell> path(FreeSpaceGrid::Cell target) const;

    private:
        FreeSpaceGrid::Cell source_{FreeSpaceGrid::kNone};
        std::vector<float> dist_;
        std::vector<FreeSpaceGrid::Cell> parent_;
        std::vector<std::uint8_t> settled_;
    };
}  // namespace hire::planners

#endif
