// OccupancyMap persistence as OctoMap binary (.bt) files. OctoMap's reader recurses on whatever
// bytes it is given (a truncated or corrupt file can send it past the end of the stream or down
// without bound), so the file is parsed and its node stream checked here before OctoMap sees it.
#include <octomap/OcTree.h>
#include <cmath>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>

#include "MapGrid.h"
#include "MapTree.h"
#include "hire/core/FileAccess.h"
#include "hire/map/OccupancyMap.h"
#include "hire/map/OctomapFile.h"

namespace hire
{
    namespace
    {
        const std::string kBinaryHeader = "# Octomap OcTree binary file";
        /// Depth of OctoMap's trees (16 levels of 16-bit keys).
        constexpr int kTreeDepth = 16;
        /// Children per octree node.
        constexpr int kChildren = 8;

        InvalidInput badFile(const std::string &path, const std::string &why)
        {
            return InvalidInput("OctoMap file '" + path + "': " + why);
        }

        /// Checks the node stream from data[pos]: every inner node has 2 bytes and at least one
        /// child, and no inner node sits at the leaf level. Counts nodes into count.
        bool checkNode(const std::string &data, std::size_t &pos, int depth, std::size_t &count)
        {
            if (pos + 2 > data.size())
                return false;  // truncated
            const auto b0 = static_cast<unsigned char>(data[pos]);
            const auto b1 = static_cast<unsigned char>(data[pos + 1]);
            pos += 2;
            const unsigned bits = unsigned(b0) | (unsigned(b1) << 8);  // 2 bits per child
            int nInner = 0, nChildren = 0;
            for (int i = 0; i < kChildren; ++i)
            {
                const unsigned code = (bits >> (2 * i)) & 3u;  // bit 0: "free", bit 1: "occupied"
                if (code == 0u)
                    continue;
                ++nChildren;
                if (code == 3u)
                    ++nInner;
            }
            if (nChildren == 0)
                return false;
            count += std::size_t(nChildren);
            if (nInner > 0 && depth + 1 >= kTreeDepth)
                return false;  // children of leaf-level voxels
            for (int k = 0; k < nInner; ++k)
                if (!checkNode(data, pos, depth + 1, count))
                    return false;
            return true;
        }
    }  // namespace

    void OccupancyMap::save(const std::string &path) const
    {
        std::ofstream out(path, std::ios_base::binary | std::ios_base::trunc);
        if (!out.is_open())
            throw InvalidInput("cannot open '" + path + "' for writing the map");
        tree_->writeBinaryConst(out);
        out.close();
        if (!out)
            throw InvalidInput("writing the map to '" + path + "' failed");
    }

    std::string readOctomapBinary(const std::string &path, double *resolution)
    {
        const std::string data = readFileText(path, "OctoMap file");

        // Header: the magic line, then "id", "size", "res" lines (comments allowed) up to "data".
        std::istringstream header(data);
        std::string line;
        if (!std::getline(header, line) ||
            line.compare(0, kBinaryHeader.size(), kBinaryHeader) != 0)
            throw badFile(path, "not an OctoMap binary tree (missing \"" + kBinaryHeader + "\")");
        std::string id;
        double res = -1.0;
        long long size = -1;
        bool sawData = false;
        while (!sawData && std::getline(header, line))
        {
            std::istringstream tokens(line);
            std::string token;
            if (!(tokens >> token) || token[0] == '#')
                continue;
            if (token == "id")
                tokens >> id;
            else if (token == "size")
                tokens >> size;
            else if (token == "res")
                tokens >> res;
            else if (token == "data")
                sawData = true;
            else
                throw badFile(path, "unexpected header entry '" + token + "'");
            if (tokens.fail())
                throw badFile(path, "malformed header line '" + line + "'");
        }
        if (!sawData)
            throw badFile(path, "truncated header (no \"data\" line)");
        if (id != "OcTree")
            throw badFile(path, "holds a '" + id + "' tree, expected OcTree");
        if (!(std::isfinite(res) && res > 0.0 && res <= 10.0))
            throw badFile(path, "resolution " + std::to_string(res) + " is not in (0, 10]");
        if (size < 0)
            throw badFile(path, "missing or negative node count");

        const auto start = header.tellg();
        std::size_t pos = start < 0 ? data.size() : std::size_t(start), count = 0;
        if (size > 0)
        {
            count = 1;  // the root
            if (!checkNode(data, pos, 0, count))
                throw badFile(path, "corrupt or truncated node data");
        }
        if (count != std::size_t(size))
            throw badFile(path, "node data holds " + std::to_string(count) +
                                    " nodes, header says " + std::to_string(size));
        if (resolution)
            *resolution = res;
        return data;
    }

    std::unique_ptr<OccupancyMap> OccupancyMap::fromBinary(const std::string &data, double res,
                                                           MapParams params,
                                                           const std::string &what)
    {
        params.sensor.validate();
        auto tree = std::make_unique<MapTree>(res);
        grid::applySensorModel(*tree, params.sensor);
        std::istringstream body(data);
        if (!tree->readBinary(body))
            throw InvalidInput(what + ": OctoMap could not read the tree");

        params.resolution = tree->getResolution();
        if (params.bounds.isEmpty())
        {
            if (!tree->getRoot())
                throw InvalidInput(what + ": holds no voxels, so MapParams::bounds must be given");
            Vec3 lo, hi;
            tree->getMetricMin(lo.x(), lo.y(), lo.z());
            tree->getMetricMax(hi.x(), hi.y(), hi.z());
            params.bounds = Box3(lo, hi);
        }
        return std::unique_ptr<OccupancyMap>(new OccupancyMap(params, std::move(tree)));
    }

    std::unique_ptr<OccupancyMap> OccupancyMap::load(const std::string &path, MapParams params)
    {
        params.sensor.validate();
        double res = 0.0;
        const std::string data = readOctomapBinary(path, &res);
        return fromBinary(data, res, params, "OctoMap file '" + path + "'");
    }

    std::unique_ptr<OccupancyMap> OccupancyMap::fromOctree(const octomap::OcTree &tree,
                                                           MapParams params)
    {
        std::ostringstream data;
        if (!tree.writeBinaryConst(data))
            throw InvalidInput("OccupancyMap::fromOctree: OctoMap could not serialise the tree");
        return fromBinary(data.str(), tree.getResolution(), params,
                          "OccupancyMap::fromOctree: the tree");
    }

    std::unique_ptr<OccupancyMap> OccupancyMap::load(const std::string &path)
    {
        MapParams params;
        params.bounds = Box3();
        return load(path, params);
    }
}  // namespace hire
