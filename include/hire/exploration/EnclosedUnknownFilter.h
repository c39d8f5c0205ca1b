#ifndef HIRE_EXPLORATION_ENCLOSED_UNKNOWN_FILTER_H
#define HIRE_EXPLORATION_ENCLOSED_UNKNOWN_FILTER_H

#include <cstddef>

#include "hire/map/OccupancyMap.h"

namespace hire::exploration
{
    /// Tunables of the enclosed-unknown filter (ours; not in the paper).
    struct EnclosedUnknownParams
    {
        bool enabled{true};
        /// A component is enclosed when at least this fraction of its boundary faces are occupied
        /// voxels, [0.3, 1] (the map's bounds count neither way). Rays grazing a face free much
        /// of the voxel layer it cuts: the insides of the corridor's 2 m boxes have 0.3-0.8 of
        /// their faces occupied, a cabinet seen from two sides (the two others unseen, their
        /// voxels in front freed by rays passing by) about 0.4; an unexplored pocket (under a
        /// table, behind a box) 0-0.3. Too high a fraction leaves insides unknown, and HIRE
        /// flies to views of them that see only their faces (docs/design.md).
        double minOccupiedBoundary{0.4};
        /// Largest component (m^3) that may be filled: a 1.8 x 1 x 2 m box holds 3.6 m^3; a small
        /// unexplored room (>= 2 x 2 x 2.5 m) must never be filled, [0, 1e4].
        double maxVolume{5.0};
        double period{
            10.0};  ///< simulated seconds between runs (it floods all unknown space), [0, 1e4]
        void validate() const;
        static const ParamTable<EnclosedUnknownParams> &table();  ///< keys, ranges, meanings
    };

    /**
     * Unknown space that observed surfaces enclose is the inside of an obstacle: the camera stops
     * at the surface and can never see it. OctoMap's sensor model leaves surface voxels hit at
     * grazing angles below the occupancy threshold, so the information gain looks through these
     * gaps and keeps rating views of box interiors as informative. This filter finds the
     * 6-connected components of unknown voxels inside the map bounds whose boundary is mostly
     * occupied and which are small (maxVolume) and marks them occupied.
     */
    class EnclosedUnknownFilter
    {
    public:
        explicit EnclosedUnknownFilter(
            const EnclosedUnknownParams &params = EnclosedUnknownParams());
        /// Runs the filter; returns the number of voxels marked occupied.
        std::size_t apply(OccupancyMap &map) const;

    private:
        EnclosedUnknownParams params_;
    };
}  // namespace hire::exploration

#endif
