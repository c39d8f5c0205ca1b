#ifndef HIRE_EXPLORATION_REACHABLE_SET_H
#define HIRE_EXPLORATION_REACHABLE_SET_H

#include <cstddef>
#include <functional>
#include <vector>

#include "hire/core/Types.h"

namespace hire::exploration
{
    /**
     * Where the centre of a person out of view can be (the dynamic module of paper IV-D, made
     * safe for people who leave the camera's view): a horizontal grid around the person's last
     * detected centre holding, per cell, the earliest time the centre can reach the cell's
     * centre. The person walks at most speed (per axis) from its last detection, at most cap
     * (per axis) away from it, so with no other information the set at time t is the box
     * origin +/- min(speed * (t - stamp), cap) that PeopleTracker used before.
     *
     * Negative information shrinks it: a cell the camera sees empty at t (a person centred
     * there would have been detected) cannot hold the person at t, and is reached again only
     * from the cells still possible at t, at the walking speed. A set looked at while the
     * person is elsewhere thus keeps its cleared side clear, and regrows from where the person
     * can be once the camera turns away.
     *
     * The cells are step seconds of walking long on each axis (speed * step), so the box
     * model's metric, max(|dx| / speed.x, |dy| / speed.y), is the grid's Chebyshev distance
     * times step, and a two-pass chamfer over the eight neighbours propagates arrival times
     * exactly. Where that would need more than maxCells cells on a side of the origin, cells
     * are longer and the propagation underestimates arrival times (a larger set, never a
     * smaller one). A cell counts as possible from one step before its centre is reached: a
     * centre stands for the whole cell.
     */
    class ReachableSet
    {
    public:
        /// A set for a person last detected centred at origin at time stamp; speed (m/s, x and y
        /// used, each >= 0; 0: no growth on that axis), cap (m, > 0), step (s, > 0) and
        /// maxCells (>= 1) as above. Throws InvalidInput for non-finite or out-of-range values.
        ReachableSet(const Vec3 &origin, double stamp, const Vec3 &speed, double cap, double step,
                     int maxCells);

        /// Removes from the set at time t the cells whose centre `seen` says is in view and
        /// unoccluded (a person centred there would have been detected). seen is asked only
        /// about cells the person can be in at t. Returns true when the set changed.
        bool clear(double t, const std::function<bool(const Vec3 &)> &seen);

        /// True when no cell can hold the person at time t (every place it could be was seen
        /// empty: the track no longer describes anyone).
        bool empty(double t) const;

        /// The box of centres the person can have at time t (z: the detected centre's height),
        /// inside the box model's box for t; empty (isEmpty()) when empty(t).
        Box3 centreBounds(double t) const;

    private:
        /// Grid of one axis: cells on each side of the origin's, their length and walking time.
        struct Axis
        {
            int half{0};
            double cell{0.0};
            double time{0.0};
        };
        static Axis makeAxis(double speed, double cap, double step, int maxCells);
        std::size_t index(int i, int j) const { return std::size_t(j) * nx_ + std::size_t(i); }
        Vec3 cellCentre(int i, int j) const;
        bool possible(std::size_t k, double t) const { return arrival_[k] <= t + slack_; }
        /// Box model's half extents of the centres at t (growth since stamp, capped).
        Vec3 modelGrowth(double t) const;

        Vec3 origin_;
        double stamp_;
        Vec3 speed_;
        double cap_;
        Axis x_, y_;
        std::size_t nx_, ny_;
        double slack_;                 ///< time to walk a cell: its centre stands for the cell
        std::vector<double> arrival_;  ///< earliest arrival at each cell's centre (s)
    };
}  // namespace hire::exploration

#endif
