#ifndef HIRE_CORE_TYPES_H
#define HIRE_CORE_TYPES_H

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace hire
{
    /// A point or vector in the world frame (x forward/east, y left/north, z up), metres.
    using Vec3 = Eigen::Vector3d;
    /// An axis-aligned box in the world frame, metres.
    using Box3 = Eigen::AlignedBox3d;
    /// Positive infinity: "no hit", "no limit", the start of a minimum.
    inline constexpr double kInfinity = std::numeric_limits<double>::infinity();
    /// The circle's half turn (rad).
    inline constexpr double kPi = 3.14159265358979323846;

    /// Thrown for every bad input (NaN pose, malformed file, out-of-range parameter...). The
    /// message names the problem; the object that threw is left unchanged.
    class InvalidInput : public std::invalid_argument
    {
    public:
        using std::invalid_argument::invalid_argument;
    };

    /// True when every component of the vector is finite (no NaN, no infinity).
    template <typename Derived>
    inline bool allFinite(const Eigen::MatrixBase<Derived> &v)
    {
        return v.allFinite();
    }

    /// Throws InvalidInput("<what> must be finite") unless v is finite.
    template <typename Derived>
    inline void requireFinite(const Eigen::MatrixBase<Derived> &v, const std::string &what)
    {
        if (!v.allFinite())
            throw InvalidInput(what + " must be finite (got NaN or infinity)");
    }

    /// Summed length of the segments between consecutive points (0 for fewer than two).
    inline double polylineLength(const std::vector<Vec3> &points)
    {
        double length = 0.0;
        for (std::size_t i = 1; i < points.size(); ++i)
            length += (points[i] - points[i - 1]).norm();
        return length;
    }

    /// Shortest decimal text of v that reads back as exactly v ("0.1", "1e-05", "2147483647"); for
    /// messages, configuration files and the documents.
    inline std::string formatNumber(double v)
    {
        char buf[40];
        if (v == std::floor(v) && std::fabs(v) < 1e15)
        {
            std::snprintf(buf, sizeof buf, "%.0f", v);
            return buf;
        }
        for (int precision = 1; precision <= 17; ++precision)
        {
            std::snprintf(buf, sizeof buf, "%.*g", precision, v);
            if (std::strtod(buf, nullptr) == v)
                break;
        }
        return buf;
    }

    /// Throws InvalidInput("<what> must be in [lo, hi], got <value>") unless lo <= value <= hi.
    inline void requireInRange(double value, double lo, double hi, const std::string &what)
    {
        if (!(value >= lo && value <= hi))
            throw InvalidInput(what + " must be in [" + formatNumber(lo) + ", " + formatNumber(hi) +
                               "], got " + formatNumber(value));
    }
}  // namespace hire

#endif
