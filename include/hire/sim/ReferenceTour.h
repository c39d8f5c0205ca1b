#ifndef HIRE_SIM_REFERENCE_TOUR_H
#define HIRE_SIM_REFERENCE_TOUR_H

#include <cstddef>
#include <vector>

#include "hire/sim/GroundTruth.h"

namespace hire::sim
{
    /// Parameters of the known-map reference tour (ReferenceTour).
    struct ReferenceTourParams
    {
        /// Camera range (m), (0, 100]: the episode's min(camera range, depth max range).
        double range{5.0};
        /// Full horizontal and vertical field of view of the level camera (deg), [1, 179].
        double hfovDeg{86.0};
        double vfovDeg{57.0};
        /// Yaws tried at each candidate position (evenly spaced from 0), [1, 32].
        int yawBins{8};
        /// Spacing of the candidate positions across and up (m), [0.05, 10]; rounded to whole
        /// ground-truth voxels.
        double viewSpacing{1.0};
        double heightSpacing{1.0};
        /// Angle between neighbouring rays of the visibility cast (deg), [0.1, 30].
        double rayStepDeg{4.0};
        /// Edge of the bookkeeping cells (m), [0.05, 2], rounded to whole ground-truth voxels:
        /// coverage is counted, and tours are routed, on cells of this size.
        double cellSize{0.3};
        /// Fraction of the viewable voxels the views must see, (0, 1].
        double coverageTarget{0.95};
        /// 2-opt sweeps of the tour (OpenTour), [0, 1e6].
        int maxTwoOptPasses{100};
        void validate() const;  ///< throws InvalidInput naming the bad field
    };

    /// One view of the reference tour: where the camera stands and where it looks.
    struct ReferenceView
    {
        Vec3 position;
        double yaw{0.0};  ///< rad, in [0, 2 pi)
    };

    /**
     * A known-map reference for exploration (summary.json `reference_length_m`, `efficiency`):
     * from the ground truth after GroundTruth::computeRobotReach, a set of views that see at
     * least params.coverageTarget of the viewable voxels and a short tour through them from the
     * start over the places the planner's box can be flown to.
     *
     * Candidates: in every block of viewSpacing x viewSpacing x heightSpacing, the box-reachable
     * voxel centre nearest the block's centre, with yawBins yaws. Visibility: from each
     * candidate, rays every rayStepDeg over all azimuths and the vertical field of view walk the
     * voxel grid (exact traversal) to the first voxel inside static geometry or params.range; a
     * viewable voxel a ray passes is seen by the yaws whose pinhole frustum holds the ray. What
     * is counted is cells of cellSize: a cell weighs its number of viewable voxels and is seen
     * once a ray crosses one of them. Views are chosen by greedy set cover (the view adding the
     * most unseen weight, lazily re-evaluated; ties to the lower candidate and yaw) until the
     * target is met or no view adds anything. Tour: shortest paths over the cells holding a
     * box-reachable centre (26-connected, between cell centres), an open tour from the start's
     * cell through the views' positions by nearest neighbour + 2-opt (OpenTour); yawing is free.
     *
     * An approximation of a shortest known-map coverage tour, not a bound on it: greedy set
     * cover and 2-opt are heuristics (a shorter tour may exist), the candidate lattice and the
     * cells are coarse, the camera is level and sees a cell when it sees one of its voxels
     * (counting too much), and the robot's dynamics are ignored. Deterministic.
     */
    class ReferenceTour
    {
    public:
        /// Throws InvalidInput for bad parameters. Before computeRobotReach, or when nothing is
        /// viewable, the tour is empty: length 0, coverage 0.
        ReferenceTour(const GroundTruth &truth, const Vec3 &start,
                      const ReferenceTourParams &params = ReferenceTourParams());

        /// Length of the tour from the start through every view (m).
        double length() const { return length_; }
        /// Weight of the viewable cells the views see over the total, in [0, 1].
        double coverage() const { return coverage_; }
        /// The chosen views in tour order (views at one position are consecutive).
        const std::vector<ReferenceView> &views() const { return views_; }
        /// Candidate positions tried.
        std::size_t candidateCount() const { return candidates_; }

    private:
        double length_{0.0};
        double coverage_{0.0};
        std::vector<ReferenceView> views_;
        std::size_t candidates_{0};
    };
}  // namespace hire::sim

#endif
