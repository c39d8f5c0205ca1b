#ifndef HIRE_SIM_PROCEDURAL_DETAIL_H
#define HIRE_SIM_PROCEDURAL_DETAIL_H

// Helpers shared by the procedural generators (not installed).

#include <cstdint>
#include <random>
#include <string>

#include "hire/sim/World.h"

namespace hire::sim::detail
{
    /// Seeded generator with portable draws (std:: distributions differ between libraries; these
    /// give the same world for the same seed everywhere).
    class Rng
    {
    public:
        explicit Rng(std::uint64_t seed) : engine_(seed) {}
        /// Uniform in [0, 1).
        double unit() { return double(engine_() >> 11) * 0x1.0p-53; }
        /// Uniform in [lo, hi] (lo when hi <= lo).
        double uniform(double lo, double hi) { return hi > lo ? lo + (hi - lo) * unit() : lo; }
        /// Uniform integer in [0, n).
        std::size_t index(std::size_t n) { return n ? std::size_t(unit() * double(n)) % n : 0; }
        bool chance(double p) { return unit() < p; }
        /// Uniform in the box [lo, hi] per axis (uniform() each), drawn z, y, x in statements of
        /// their own: the order of a call's arguments is unspecified (GCC evaluates them last
        /// to first, clang first to last); z-y-x is the order GCC's builds drew the worlds in.
        Vec3 uniform(const Vec3 &lo, const Vec3 &hi)
        {
            const double z = uniform(lo.z(), hi.z());
            const double y = uniform(lo.y(), hi.y());
            const double x = uniform(lo.x(), hi.x());
            return Vec3(x, y, z);
        }

    private:
        std::mt19937_64 engine_;
    };

    /// Axis-aligned box from its min and max corners.
    inline OrientedBox boxBetween(const std::string &name, const Vec3 &lo, const Vec3 &hi)
    {
        OrientedBox b;
        b.name = name;
        b.center = 0.5 * (lo + hi);
        b.size = hi - lo;
        return b;
    }

    /// Throws InvalidInput("<what> must be in [lo, hi]") for each component of v.
    inline void requireVecInRange(const Vec3 &v, const Vec3 &lo, const Vec3 &hi,
                                  const std::string &what)
    {
        requireFinite(v, what);
        for (int i = 0; i < 3; ++i)
            requireInRange(v[i], lo[i], hi[i], what + "[" + std::to_string(i) + "]");
    }
}  // namespace hire::sim::detail

#endif
