#ifndef HIRE_PLANNERS_HIRE_VOXEL_MASK_H
#define HIRE_PLANNERS_HIRE_VOXEL_MASK_H

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace hire::planners
{
    /**
     * A set of cells of an OccupancyMap's dense grid (OccupancyMap::gridSize() indices), one bit
     * per cell, allocated on the first insert. HIRE keeps the unknown voxels its view model said
     * a reached goal saw, and which stayed unknown, in one (InformationGain::evaluate skips
     * them). Cells outside the grid are never members. Not thread-safe for writes; const
     * queries are.
     */
    class VoxelMask
    {
    public:
        VoxelMask() = default;
        explicit VoxelMask(const Eigen::Vector3i &gridSize) : size_(gridSize.cwiseMax(0)) {}

        const Eigen::Vector3i &gridSize() const { return size_; }
        /// Number of members.
        std::size_t count() const { return count_; }
        bool empty() const { return count_ == 0; }

        bool contains(const Eigen::Vector3i &v) const
        {
            if (bits_.empty() || !inside(v))
                return false;
            const std::size_t i = linear(v);
            return (bits_[i >> 6] >> (i & 63)) & 1u;
        }
        /// Adds v; false when it was a member already or lies outside the grid.
        bool insert(const Eigen::Vector3i &v)
        {
            if (!inside(v))
                return false;
            if (bits_.empty())
                bits_.assign((std::size_t(size_.x()) * size_.y() * size_.z() + 63) / 64, 0);
            const std::size_t i = linear(v);
            const std::uint64_t bit = std::uint64_t(1) << (i & 63);
            if (bits_[i >> 6] & bit)
                return false;
            bits_[i >> 6] |= bit;
            ++count_;
            return true;
        }
        void clear()
        {
            bits_.clear();
            count_ = 0;
        }

    private:
        bool inside(const Eigen::Vector3i &v) const
        {
            return (v.array() >= 0).all() && (v.array() < size_.array()).all();
        }
        std::size_t linear(const Eigen::Vector3i &v) const
        {
            return (std::size_t(v.z()) * std::size_t(size_.y()) + std::size_t(v.y())) *
                       std::size_t(size_.x()) +
                   std::size_t(v.x());
        }

        Eigen::Vector3i size_{Eigen::Vector3i::Zero()};
        std::vector<std::uint64_t> bits_;
        std::size_t count_{0};
    };
}  // namespace hire::planners

#endif
