#include "hire/exploration/EnclosedUnknownFilter.h"

#include <vector>

namespace hire::exploration
{
    const ParamTable<EnclosedUnknownParams> &EnclosedUnknownParams::table()
    {
        using E = EnclosedUnknownParams;
        static const ParamTable<E> t =
            ParamTable<E>()
                .flag("enabled", &E::enabled, "EnclosedUnknownParams::enabled",
                      "fill unknown space enclosed by observed surfaces")
                .real("min_occupied_boundary", &E::minOccupiedBoundary,
                      ParamRange::closed(0.3, 1.0), "EnclosedUnknownParams::minOccupiedBoundary",
                      "fraction of boundary faces that must be occupied")
                .real("max_volume", &E::maxVolume, ParamRange::closed(0.0, 1e4),
                      "EnclosedUnknownParams::maxVolume", "largest component filled (m^3)")
                .real("period", &E::period, ParamRange::closed(0.0, 1e4),
                      "EnclosedUnknownParams::period", "simulated seconds between runs");
        return t;
    }

    void EnclosedUnknownParams::validate() const
    {
        table().check(*this);
    }

    EnclosedUnknownFilter::EnclosedUnknownFilter(const EnclosedUnknownParams &params)
        : params_(params)
    {
        params_.validate();
    }

    std::size_t EnclosedUnknownFilter::apply(OccupancyMap &map) const
    {
        if (!params_.enabled)
            return 0;
        const Eigen::Vector3i n = map.gridSize();
        const std::size_t total = std::size_t(n.x()) * n.y() * n.z();
        const double voxel = map.voxelVolume();
        const std::size_t maxVoxels = std::size_t(params_.maxVolume / voxel);
        auto lin = [&](const Eigen::Vector3i &i)
        { return (std::size_t(i.z()) * n.y() + i.y()) * n.x() + i.x(); };
        std::vector<std::uint8_t> seen(total, 0);
        std::vector<Eigen::Vector3i> component, stack;
        const Eigen::Vector3i steps[6] = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                          {0, -1, 0}, {0, 0, 1},  {0, 0, -1}};
        std::size_t filled = 0;
        for (int z = 0; z < n.z(); ++z)
            for (int y = 0; y < n.y(); ++y)
                for (int x = 0; x < n.x(); ++x)
                {
                    const Eigen::Vector3i s(x, y, z);
                    if (seen[lin(s)] || map.stateAt(s) != VoxelState::Unknown)
                        continue;
                    // Flood the component, counting its boundary faces by the neighbour's state;
                    // its voxels are kept only while it may still be filled (not the unexplored
                    // space, millions of voxels).
                    component.clear();
                    stack.assign(1, s);
                    seen[lin(s)] = 1;
                    std::size_t size = 0, occupied = 0, other = 0;
                    while (!stack.empty())
                    {
                        const Eigen::Vector3i c = stack.back();
                        stack.pop_back();
                        if (++size <= maxVoxels)
                            component.push_back(c);
                        for (const Eigen::Vector3i &d : steps)
                        {
                            const Eigen::Vector3i m = c + d;
                            if ((m.array() < 0).any() || (m.array() >= n.array()).any())
                                continue;  // the bounds (floor, ceiling) neither open nor close it
                            const VoxelState st = map.stateAt(m);
                            if (st == VoxelState::Unknown)
                            {
                                if (!seen[lin(m)])
                                {
                                    seen[lin(m)] = 1;
                                    stack.push_back(m);
                                }
                            }
                            else
                                (st == VoxelState::Occupied ? occupied : other)++;
                        }
                    }
                    if (size > maxVoxels || occupied + other == 0 ||
                        double(occupied) < params_.minOccupiedBoundary * double(occupied + other))
                        continue;
                    const Vec3 h = Vec3::Constant(0.25 * map.resolution());
                    for (const Eigen::Vector3i &c : component)
                    {
                        const Vec3 p = map.indexCenter(c);
                        map.setBox(Box3(p - h, p + h), VoxelState::Occupied);
                    }
                    filled += component.size();
                }
        return filled;
    }
}  // namespace hire::exploration
