// Procedural maze (paper Sec. V: the large-scale world): a randomized depth-first spanning tree
// over square cells, so every cell is reachable from every other by exactly one corridor, with
// passages of cellSize - wallThickness >= 2 m and optional pillars that keep >= pillarClearance
// free around them.

#include <algorithm>
#include <cmath>

#include "ProceduralDetail.h"
#include "hire/sim/ProceduralWorlds.h"

namespace hire::sim
{
    using detail::boxBetween;
    using detail::Rng;

    void MazeParams::validate() const
    {
        requireInRange(wallThickness, 0.05, 1.0, "MazeParams::wallThickness");
        requireInRange(cellSize, wallThickness + 2.0, 50.0, "MazeParams::cellSize");
        detail::requireVecInRange(size,
                                  Vec3(cellSize + wallThickness, cellSize + wallThickness, 1.0),
                                  Vec3(1000, 1000, 20), "MazeParams::size");
        requireInRange(pillarProbability, 0.0, 1.0, "MazeParams::pillarProbability");
        requireInRange(pillarSizeMin, 0.1, 5.0, "MazeParams::pillarSizeMin");
        requireInRange(pillarSizeMax, pillarSizeMin, 5.0, "MazeParams::pillarSizeMax");
        requireInRange(pillarClearance, 0.6, 5.0, "MazeParams::pillarClearance");
    }

    namespace
    {
        /// Which walls between neighbouring cells the spanning tree opened.
        struct Openings
        {
            int nx, ny;
            std::vector<char> east, north;  ///< (i, j) -> (i+1, j) and (i, j) -> (i, j+1)
            bool eastOpen(int i, int j) const { return east[std::size_t(j * nx + i)]; }
            bool northOpen(int i, int j) const { return north[std::size_t(j * nx + i)]; }
        };

        /// Iterative randomized depth-first search from cell (0, 0).
        Openings spanningTree(int nx, int ny, Rng &rng)
        {
            Openings o{nx, ny, std::vector<char>(std::size_t(nx * ny), 0),
                       std::vector<char>(std::size_t(nx * ny), 0)};
            std::vector<char> visited(std::size_t(nx * ny), 0);
            std::vector<std::pair<int, int>> stack{{0, 0}};
            visited[0] = 1;
            while (!stack.empty())
            {
                const auto [i, j] = stack.back();
                std::pair<int, int> next[4];
                int n = 0;
                const int di[4] = {1, -1, 0, 0}, dj[4] = {0, 0, 1, -1};
                for (int k = 0; k < 4; ++k)
                {
                    const int a = i + di[k], b = j + dj[k];
                    if (a >= 0 && b >= 0 && a < nx && b < ny && !visited[std::size_t(b * nx + a)])
                        next[n++] = {a, b};
                }
                if (n == 0)
                {
                    stack.pop_back();
                    continue;
                }
                const auto [a, b] = next[rng.index(std::size_t(n))];
                if (a != i)
                    o.east[std::size_t(j * nx + std::min(a, i))] = 1;
                else
                    o.north[std::size_t(std::min(b, j) * nx + i)] = 1;
                visited[std::size_t(b * nx + a)] = 1;
                stack.emplace_back(a, b);
            }
            return o;
        }
    }  // namespace

    World makeMazeWorld(const MazeParams &p, std::uint64_t seed)
    {
        p.validate();
        Rng rng(seed);
        const double t = p.wallThickness, H = p.size.z();
        const int nx = std::max(1, int(std::floor((p.size.x() - t) / p.cellSize)));
        const int ny = std::max(1, int(std::floor((p.size.y() - t) / p.cellSize)));
        const double cx = (p.size.x() - t) / nx, cy = (p.size.y() - t) / ny;  // stretched cells
        const auto lineX = [&](int i) { return 0.5 * t + i * cx; };
        const auto lineY = [&](int j) { return 0.5 * t + j * cy; };
        const Openings o = spanningTree(nx, ny, rng);

        World w;
        w.name = "maze";
        w.bounds = Box3(Vec3::Zero(), p.size);
        // Walls on the lines x = lineX(i), merged over consecutive closed cell edges.
        for (int i = 0; i <= nx; ++i)
            for (int j = 0; j < ny;)
            {
                const auto closed = [&](int jj)
                { return i == 0 || i == nx || !o.eastOpen(i - 1, jj); };
                if (!closed(j))
                {
                    ++j;
                    continue;
                }
                int j1 = j;
                while (j1 + 1 < ny && closed(j1 + 1))
                    ++j1;
                w.boxes.push_back(boxBetween("wall_x" + std::to_string(i) + "_" + std::to_string(j),
                                             Vec3(lineX(i) - 0.5 * t, lineY(j) - 0.5 * t, 0),
                                             Vec3(lineX(i) + 0.5 * t, lineY(j1 + 1) + 0.5 * t, H)));
                j = j1 + 1;
            }
        for (int j = 0; j <= ny; ++j)
            for (int i = 0; i < nx;)
            {
                const auto closed = [&](int ii)
                { return j == 0 || j == ny || !o.northOpen(ii, j - 1); };
                if (!closed(i))
                {
                    ++i;
                    continue;
                }
                int i1 = i;
                while (i1 + 1 < nx && closed(i1 + 1))
                    ++i1;
                w.boxes.push_back(boxBetween("wall_y" + std::to_string(j) + "_" + std::to_string(i),
                                             Vec3(lineX(i) - 0.5 * t, lineY(j) - 0.5 * t, 0),
                                             Vec3(lineX(i1 + 1) + 0.5 * t, lineY(j) + 0.5 * t, H)));
                i = i1 + 1;
            }
        // Pillars, never in the start cell, each >= pillarClearance from the cell's walls.
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i)
            {
                if ((i == 0 && j == 0) || !rng.chance(p.pillarProbability))
                    continue;
                const Vec3 half = 0.5 * rng.uniform(Vec3(p.pillarSizeMin, p.pillarSizeMin, H),
                                                    Vec3(p.pillarSizeMax, p.pillarSizeMax, H));
                const double offX = 0.5 * (cx - t) - half.x() - p.pillarClearance;
                const double offY = 0.5 * (cy - t) - half.y() - p.pillarClearance;
                if (offX < 0.0 || offY < 0.0)
                    continue;
                const Vec3 c = Vec3(0.5 * (lineX(i) + lineX(i + 1)),
                                    0.5 * (lineY(j) + lineY(j + 1)), 0.5 * H) +
                               rng.uniform(Vec3(-offX, -offY, 0.0), Vec3(offX, offY, 0.0));
                w.boxes.push_back(boxBetween(
                    "pillar_" + std::to_string(i) + "_" + std::to_string(j), c - half, c + half));
            }
        w.start = Vec3(0.5 * (lineX(0) + lineX(1)), 0.5 * (lineY(0) + lineY(1)),
                       WorldOptions().takeoffHeight);
        return w;
    }
}  // namespace hire::sim
