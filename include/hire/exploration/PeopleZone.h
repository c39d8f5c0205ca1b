#ifndef HIRE_EXPLORATION_PEOPLE_ZONE_H
#define HIRE_EXPLORATION_PEOPLE_ZONE_H

#include <cstdint>
#include <limits>
#include <vector>

#include "hire/core/Types.h"
#include "hire/validity/ExclusionRegion.h"

namespace hire::exploration
{
    /**
     * Where people have been seen walking, below a ceiling (ours, beyond the paper's IV-D; see
     * ExplorerParams::overflyRelease): the xy cells within a radius of any detection, as a
     * column from the floor up to the ceiling. A planner given it as its validity checker's
     * exclusion explores below the people's heads only away from where they walk.
     *
     * Until setCeiling is called with a finite height it contains nothing. Not thread-safe for
     * writing; mark and setCeiling are called between planner calls (ExclusionRegion).
     */
    class PeopleZone : public validity::ExclusionRegion
    {
    public:
        /// Cells of cellSize (m) over the xy extent of bounds; a detection marks the cells whose
        /// centre lies within radius (m) of it. Throws InvalidInput for an empty or non-finite
        /// bounds, cellSize <= 0 or radius < 0.
        PeopleZone(const Box3 &bounds, double cellSize, double radius);

        /// Marks the cells within the radius, grown by extra (m, e.g. the person's half width),
        /// of p's xy (outside the bounds: the part inside).
        void mark(const Vec3 &p, double extra = 0.0);
        /// The zone holds the points below z of the marked cells.
        void setCeiling(double z) { ceiling_ = z; }
        double ceiling() const { return ceiling_; }
        std::size_t markedCells() const { return marked_; }

        bool contains(const Vec3 &p) const override;
        /// Sampled every half cell along the segment, both ends included.
        bool crosses(const Vec3 &a, const Vec3 &b) const override;

    private:
        bool cellMarked(double x, double y) const;

        Box3 bounds_;
        double cell_;
        double radius_;
        int nx_{0}, ny_{0};
        std::vector<std::uint8_t> cells_;
        std::size_t marked_{0};
        double ceiling_{-std::numeric_limits<double>::infinity()};
    };
}  // namespace hire::exploration

#endif
