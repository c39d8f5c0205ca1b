#ifndef HIRE_SIM_PROCEDURAL_WORLDS_H
#define HIRE_SIM_PROCEDURAL_WORLDS_H

#include <cstdint>
#include <string>
#include <vector>

#include "hire/sim/WorldLoader.h"

namespace hire::sim
{
    /**
     * Built-in worlds at the paper's three scales (Sec. V, Fig. 5: corridor = small, office =
     * medium, maze = large). Every generator is deterministic by seed, encloses its bounds with
     * outer walls, puts obstacles inside and is connected by construction (the tests check it with
     * the ground-truth flood fill). Sizes are (x, y, wall height) in metres; bounds are
     * [0, x] x [y0, y0 + y] x [0, height] with the walls inside them.
     */

    /// Corridor like the authors' corridor world: boxes on alternating sides of a long hall.
    struct CorridorParams
    {
        Vec3 size{40.0, 5.0, 2.5};   ///< x in [4, 1000], y in [2, 100], height in [1, 20]
        double wallThickness{0.15};  ///< m, range [0.05, 1] (the shared world's walls)
        double minPassage{1.5};      ///< free width left beside every box (m), range [1, 10]
        double boxWidthMin{1.0};     ///< box extent along the corridor (m), range [0.2, 10]
        double boxWidthMax{1.8};     ///< range [boxWidthMin, 10] (shared world: 1.0 and 1.8)
        double boxDepth{1.0};        ///< box extent across the corridor (m), range [0.2, 10]
        double boxHeight{2.0};       ///< m, range (0, height] (shared world: 2 m)
        double maxGapBehind{1.0};    ///< most free space between a box and its wall (m), [0, 10]
        double gapMin{1.5};          ///< free length between consecutive boxes (m), range [0.5, 50]
        double gapMax{4.0};          ///< range [gapMin, 50]
        double startOffset{1.0};  ///< start distance from the west wall's inner face (m), [0.3, 10]
        double startClearance{1.5};  ///< no box closer to the start along x (m), range [0, 50]
        void validate() const;       ///< throws InvalidInput naming the bad field
    };

    /// Office: rooms on both sides of a central hall, one door per room, furniture inside.
    struct OfficeParams
    {
        Vec3 size{30.0, 20.0, 2.5};      ///< x in [8, 1000], y in [8, 1000], height in [1, 20]
        double wallThickness{0.15};      ///< m, range [0.05, 1]
        double hallWidth{3.0};           ///< m, range [1.5, 20]
        double roomWidthMin{4.0};        ///< room extent along the hall (m), range [2.5, 100]
        double roomWidthMax{7.0};        ///< range [roomWidthMin, 100]
        double doorWidth{1.5};           ///< door gap (m), range [1.2, roomWidthMin - 1]
        double doorMargin{0.3};          ///< least wall beside a door (m), range [0, 5]
        int furnitureMax{2};             ///< furniture boxes tried per room, range [0, 10]
        double furnitureSizeMin{0.6};    ///< footprint edge (m), range [0.2, 5]
        double furnitureSizeMax{1.6};    ///< range [furnitureSizeMin, 5]
        double furnitureHeightMin{0.7};  ///< m, range (0, height]
        double furnitureHeightMax{2.0};  ///< m, range [furnitureHeightMin, height]
        double furnitureClearance{1.0};  ///< free gap to walls and other furniture (m), [0.6, 5]
        int placementAttempts{20};       ///< rejection-sampling tries per box, range [1, 1000]
        double startOffset{1.0};         ///< start distance from the west wall (m), [0.3, 10]
        void validate() const;           ///< throws InvalidInput naming the bad field
    };

    /// Maze: a randomized spanning tree over square cells (a perfect maze), pillars in some cells.
    struct MazeParams
    {
        Vec3 size{40.0, 40.0, 2.5};  ///< x, y in [cellSize + wallThickness, 1000], height [1, 20]
        double cellSize{4.0};        ///< m, range [wallThickness + 2, 50]: passages >= 2 m
        double wallThickness{0.2};   ///< m, range [0.05, 1]
        double pillarProbability{0.25};  ///< chance of a pillar box in a cell, range [0, 1]
        double pillarSizeMin{0.4};       ///< pillar footprint edge (m), range [0.1, 5]
        double pillarSizeMax{1.0};       ///< range [pillarSizeMin, 5]
        double pillarClearance{1.0};     ///< free gap between pillar and walls (m), range [0.6, 5]
        void validate() const;           ///< throws InvalidInput naming the bad field
    };

    /// The generators put the start at the default take-off height (WorldOptions).
    World makeCorridorWorld(const CorridorParams &params, std::uint64_t seed);
    World makeOfficeWorld(const OfficeParams &params, std::uint64_t seed);
    World makeMazeWorld(const MazeParams &params, std::uint64_t seed);

    /// `corridor`, `office`, `maze`.
    const std::vector<std::string> &builtinWorldNames();
    bool isBuiltinWorld(const std::string &name);

    /// The named generator with default parameters, opt.size (when set) and opt.seed; the start
    /// at opt.takeoffHeight. Throws InvalidInput for an unknown name (listing the known ones).
    World makeBuiltinWorld(const std::string &name, const WorldOptions &opt = WorldOptions());
}  // namespace hire::sim

#endif
