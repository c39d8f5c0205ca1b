// Procedural corridor and office worlds (paper Sec. V: small and medium scale) and the built-in
// name dispatch. Connected by construction: every box leaves the documented passage free.

#include "hire/sim/ProceduralWorlds.h"

#include <algorithm>

#include "ProceduralDetail.h"

namespace hire::sim
{
    using detail::boxBetween;
    using detail::requireVecInRange;
    using detail::Rng;

    namespace
    {
        /// Four walls of thickness t along the inside of bounds.
        void addOuterWalls(World &w, double t)
        {
            const Vec3 lo = w.bounds.min(), hi = w.bounds.max();
            w.boxes.push_back(boxBetween("wall_south", lo, Vec3(hi.x(), lo.y() + t, hi.z())));
            w.boxes.push_back(boxBetween("wall_north", Vec3(lo.x(), hi.y() - t, lo.z()), hi));
            w.boxes.push_back(boxBetween("wall_west", Vec3(lo.x(), lo.y() + t, lo.z()),
                                         Vec3(lo.x() + t, hi.y() - t, hi.z())));
            w.boxes.push_back(boxBetween("wall_east", Vec3(hi.x() - t, lo.y() + t, lo.z()),
                                         Vec3(hi.x(), hi.y() - t, hi.z())));
        }
    }  // namespace

    void CorridorParams::validate() const
    {
        requireVecInRange(size, Vec3(4, 2, 1), Vec3(1000, 100, 20), "CorridorParams::size");
        requireInRange(wallThickness, 0.05, 1.0, "CorridorParams::wallThickness");
        requireInRange(minPassage, 1.0, 10.0, "CorridorParams::minPassage");
        requireInRange(boxWidthMin, 0.2, 10.0, "CorridorParams::boxWidthMin");
        requireInRange(boxWidthMax, boxWidthMin, 10.0, "CorridorParams::boxWidthMax");
        requireInRange(boxDepth, 0.2, 10.0, "CorridorParams::boxDepth");
        requireInRange(boxHeight, 1e-3, size.z(), "CorridorParams::boxHeight");
        requireInRange(maxGapBehind, 0.0, 10.0, "CorridorParams::maxGapBehind");
        requireInRange(gapMin, 0.5, 50.0, "CorridorParams::gapMin");
        requireInRange(gapMax, gapMin, 50.0, "CorridorParams::gapMax");
        requireInRange(startOffset, 0.3, 10.0, "CorridorParams::startOffset");
        requireInRange(startClearance, 0.0, 50.0, "CorridorParams::startClearance");
        if (size.y() - 2 * wallThickness - boxDepth < minPassage)
            throw InvalidInput(
                "CorridorParams: size.y - 2 wallThickness - boxDepth must be >= minPassage");
        if (startOffset > size.x() - 2 * wallThickness)
            throw InvalidInput("CorridorParams::startOffset must lie inside the corridor");
    }

    World makeCorridorWorld(const CorridorParams &p, std::uint64_t seed)
    {
        p.validate();
        Rng rng(seed);
        const double t = p.wallThickness, L = p.size.x(), W = p.size.y();
        World w;
        w.name = "corridor";
        w.bounds = Box3(Vec3(0, -0.5 * W, 0), Vec3(L, 0.5 * W, p.size.z()));
        addOuterWalls(w, t);
        const double inner = 0.5 * W - t;  // inner face of the side walls
        // Gap allowed behind a box: the passage in front of it keeps minPassage.
        const double slack = std::min(p.maxGapBehind, 2 * inner - p.boxDepth - p.minPassage);
        double side = rng.chance(0.5) ? 1.0 : -1.0;
        double x = t + p.startOffset + p.startClearance;
        for (int i = 0;; ++i)
        {
            const double width = rng.uniform(p.boxWidthMin, p.boxWidthMax);
            if (x + width > L - t - p.gapMin)
                break;
            const double behind = rng.uniform(0.0, slack);
            const double far = inner - behind, near = far - p.boxDepth;  // |y| of the faces
            const double y0 = side > 0 ? near : -far, y1 = side > 0 ? far : -near;
            w.boxes.push_back(boxBetween("box_" + std::to_string(i), Vec3(x, y0, 0),
                                         Vec3(x + width, y1, p.boxHeight)));
            x += width + rng.uniform(p.gapMin, p.gapMax);
            side = -side;
        }
        w.start = Vec3(t + p.startOffset, 0.0, WorldOptions().takeoffHeight);
        return w;
    }

    void OfficeParams::validate() const
    {
        requireVecInRange(size, Vec3(8, 8, 1), Vec3(1000, 1000, 20), "OfficeParams::size");
        requireInRange(wallThickness, 0.05, 1.0, "OfficeParams::wallThickness");
        requireInRange(hallWidth, 1.5, 20.0, "OfficeParams::hallWidth");
        requireInRange(roomWidthMin, 2.5, 100.0, "OfficeParams::roomWidthMin");
        requireInRange(roomWidthMax, roomWidthMin, 100.0, "OfficeParams::roomWidthMax");
        requireInRange(doorWidth, 1.2, roomWidthMin - 1.0, "OfficeParams::doorWidth");
        requireInRange(doorMargin, 0.0, 5.0, "OfficeParams::doorMargin");
        requireInRange(furnitureMax, 0, 10, "OfficeParams::furnitureMax");
        requireInRange(furnitureSizeMin, 0.2, 5.0, "OfficeParams::furnitureSizeMin");
        requireInRange(furnitureSizeMax, furnitureSizeMin, 5.0, "OfficeParams::furnitureSizeMax");
        requireInRange(furnitureHeightMin, 1e-3, size.z(), "OfficeParams::furnitureHeightMin");
        requireInRange(furnitureHeightMax, furnitureHeightMin, size.z(),
                       "OfficeParams::furnitureHeightMax");
        requireInRange(furnitureClearance, 0.6, 5.0, "OfficeParams::furnitureClearance");
        requireInRange(placementAttempts, 1, 1000, "OfficeParams::placementAttempts");
        requireInRange(startOffset, 0.3, 10.0, "OfficeParams::startOffset");
        if (doorWidth + 2 * doorMargin + wallThickness > roomWidthMin)
            throw InvalidInput(
                "OfficeParams: doorWidth + 2 doorMargin + wallThickness exceed roomWidthMin");
        if (0.5 * (size.y() - hallWidth) - 1.5 * wallThickness < 2.0)
            throw InvalidInput(
                "OfficeParams: size.y leaves rooms shallower than 2 m beside the hall");
        if (size.x() - 2 * wallThickness < roomWidthMin)
            throw InvalidInput("OfficeParams: size.x is shorter than roomWidthMin");
    }

    namespace
    {
        /// Furniture in the room interior [lo, hi] (x, y): boxes at least `clearance` from the
        /// walls and from each other, so the room's free space stays connected.
        void furnish(World &w, const OfficeParams &p, Rng &rng, const Vec3 &lo, const Vec3 &hi,
                     const std::string &room)
        {
            std::vector<Box3> placed;
            for (int k = 0; k < p.furnitureMax; ++k)
                for (int attempt = 0; attempt < p.placementAttempts; ++attempt)
                {
                    const Vec3 half =
                        0.5 *
                        rng.uniform(
                            Vec3(p.furnitureSizeMin, p.furnitureSizeMin, p.furnitureHeightMin),
                            Vec3(p.furnitureSizeMax, p.furnitureSizeMax, p.furnitureHeightMax));
                    const double m = p.furnitureClearance;
                    const Vec3 cmin = lo + Vec3(m + half.x(), m + half.y(), 0);
                    const Vec3 cmax = hi - Vec3(m + half.x(), m + half.y(), 0);
                    if (cmin.x() > cmax.x() || cmin.y() > cmax.y())
                        continue;
                    const Vec3 c = rng.uniform(Vec3(cmin.x(), cmin.y(), half.z()),
                                               Vec3(cmax.x(), cmax.y(), half.z()));
                    const Box3 footprint(c - half - Vec3(m, m, 0), c + half + Vec3(m, m, 0));
                    if (std::any_of(placed.begin(), placed.end(),
                                    [&](const Box3 &b) { return b.intersects(footprint); }))
                        continue;
                    placed.emplace_back(c - half, c + half);
                    w.boxes.push_back(
                        boxBetween(room + "_furniture_" + std::to_string(k), c - half, c + half));
                    break;
                }
        }
    }  // namespace

    World makeOfficeWorld(const OfficeParams &p, std::uint64_t seed)
    {
        p.validate();
        Rng rng(seed);
        const double t = p.wallThickness, L = p.size.x(), W = p.size.y(), H = p.size.z();
        World w;
        w.name = "office";
        w.bounds = Box3(Vec3(0, -0.5 * W, 0), Vec3(L, 0.5 * W, H));
        addOuterWalls(w, t);
        const double hall = 0.5 * p.hallWidth;
        for (const double side : {1.0, -1.0})
        {
            const std::string sideName = side > 0 ? "north" : "south";
            // |y| of the room's faces: hall-wall face and outer-wall face.
            const double nearY = hall + t, farY = 0.5 * W - t;
            const double ylo = side > 0 ? nearY : -farY, yhi = side > 0 ? farY : -nearY;
            std::vector<std::pair<double, double>> doors;
            double x0 = t;
            for (int r = 0; x0 < L - t - 1e-9; ++r)
            {
                double x1 = x0 + rng.uniform(p.roomWidthMin, p.roomWidthMax);
                if (L - t - x1 < p.roomWidthMin)
                    x1 = L - t;  // the last room takes the rest
                const bool last = x1 >= L - t;
                const double ix0 = x0 + (r == 0 ? 0.0 : 0.5 * t), ix1 = x1 - (last ? 0.0 : 0.5 * t);
                const std::string room = sideName + "_room_" + std::to_string(r);
                if (!last)
                    w.boxes.push_back(boxBetween(room + "_wall", Vec3(x1 - 0.5 * t, ylo, 0),
                                                 Vec3(x1 + 0.5 * t, yhi, H)));
                const double dc = rng.uniform(ix0 + p.doorMargin + 0.5 * p.doorWidth,
                                              ix1 - p.doorMargin - 0.5 * p.doorWidth);
                doors.emplace_back(dc - 0.5 * p.doorWidth, dc + 0.5 * p.doorWidth);
                furnish(w, p, rng, Vec3(ix0, ylo, 0), Vec3(ix1, yhi, 0), room);
                x0 = x1;
            }
            // The hall wall on this side, interrupted by the doors.
            const double wy0 = side > 0 ? hall : -hall - t, wy1 = wy0 + t;
            double from = t;
            for (std::size_t d = 0; d <= doors.size(); ++d)
            {
                const double to = d < doors.size() ? doors[d].first : L - t;
                if (to > from)
                    w.boxes.push_back(boxBetween(sideName + "_hall_wall_" + std::to_string(d),
                                                 Vec3(from, wy0, 0), Vec3(to, wy1, H)));
                if (d < doors.size())
                    from = doors[d].second;
            }
        }
        w.start = Vec3(t + p.startOffset, 0.0, WorldOptions().takeoffHeight);
        return w;
    }

    const std::vector<std::string> &builtinWorldNames()
    {
        static const std::vector<std::string> names{"corridor", "office", "maze"};
        return names;
    }

    bool isBuiltinWorld(const std::string &name)
    {
        const auto &n = builtinWorldNames();
        return std::find(n.begin(), n.end(), name) != n.end();
    }

    World makeBuiltinWorld(const std::string &name, const WorldOptions &opt)
    {
        opt.validate();
        World w;
        if (name == "corridor")
        {
            CorridorParams p;
            p.size = opt.size.value_or(p.size);
            w = makeCorridorWorld(p, opt.seed);
        }
        else if (name == "office")
        {
            OfficeParams p;
            p.size = opt.size.value_or(p.size);
            w = makeOfficeWorld(p, opt.seed);
        }
        else if (name == "maze")
        {
            MazeParams p;
            p.size = opt.size.value_or(p.size);
            w = makeMazeWorld(p, opt.seed);
        }
        else
            throw InvalidInput(
                "unknown built-in world '" + name +
                "' (known: corridor, office, maze; files: .world, .sdf, .bt, .yaml, .yml)");
        w.start.z() = opt.takeoffHeight;
        return w;
    }
}  // namespace hire::sim
