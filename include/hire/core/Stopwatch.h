#ifndef HIRE_CORE_STOPWATCH_H
#define HIRE_CORE_STOPWATCH_H

#include <chrono>

namespace hire
{
    /// The clock of every wall-time budget and component time (monotonic).
    using SteadyClock = std::chrono::steady_clock;

    /// Wall time from t0 to now (ms).
    inline double millisecondsSince(SteadyClock::time_point t0)
    {
        return std::chrono::duration<double, std::milli>(SteadyClock::now() - t0).count();
    }
}  // namespace hire

#endif
