#ifndef HIRE_CORE_BACKTRACK_METER_H
#define HIRE_CORE_BACKTRACK_METER_H

#include <cstdint>
#include <unordered_map>

#include "hire/core/Types.h"

namespace hire
{
    /**
     * Back-tracking along a flight: the length flown through cells (cubes of `cell` metres)
     * that the flight last left `age` seconds ago or more (every move of such a stay, counted
     * by the cell it ends in). A robot that sweeps a region once flies none; one that leaves a
     * room and comes back for what it left there flies its way back in and out again. Not
     * thread-safe.
     */
    class BacktrackMeter
    {
    public:
        /// cell > 0 (m) and age > 0 (s); throws InvalidInput otherwise.
        explicit BacktrackMeter(double cell = 1.0, double age = 30.0);

        /// Adds the move from the previous position to p at time t (non-decreasing); returns
        /// its back-tracked length (0 or the move's length; 0 for the first position).
        double add(double t, const Vec3 &p);
        /// Back-tracked length over every move added (m).
        double total() const { return total_; }

    private:
        double cell_, age_;
        std::unordered_map<std::int64_t, double> lastVisit_;  ///< cell -> end of its last stay
        std::int64_t current_{0};                             ///< the cell of the stay under way
        bool backtracking_{false};  ///< that stay came back to a cell left age ago or more
        Vec3 last_{Vec3::Zero()};
        double lastTime_{0.0};
        bool started_{false};
        double total_{0.0};
    };
}  // namespace hire

#endif
