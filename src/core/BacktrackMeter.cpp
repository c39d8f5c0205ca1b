#include "hire/core/BacktrackMeter.h"

#include <cmath>

namespace hire
{
    BacktrackMeter::BacktrackMeter(double cell, double age) : cell_(cell), age_(age)
    {
        if (!(cell > 0.0) || !std::isfinite(cell) || !(age > 0.0) || !std::isfinite(age))
            throw InvalidInput("BacktrackMeter cell and age must be finite and positive");
    }

    double BacktrackMeter::add(double t, const Vec3 &p)
    {
        const Eigen::Vector3i c = (p / cell_).array().floor().cast<int>();
        // 21 bits per axis: distinct cells within 2^21 cells of each other.
        const std::int64_t key = ((std::int64_t(c.x()) & 0x1FFFFF) << 42) |
                                 ((std::int64_t(c.y()) & 0x1FFFFF) << 21) |
                                 (std::int64_t(c.z()) & 0x1FFFFF);
        if (!started_ || key != current_)
        {
            if (started_)
                lastVisit_[current_] = lastTime_;  // the stay there ended at the last sample
            const auto it = lastVisit_.find(key);
            backtracking_ = it != lastVisit_.end() && t - it->second >= age_;
            current_ = key;
        }
        const double back = started_ && backtracking_ ? (p - last_).norm() : 0.0;
        last_ = p;
        lastTime_ = t;
        started_ = true;
        total_ += back;
        return back;
    }
}  // namespace hire
