#ifndef HIRE_MAP_OCTOMAP_FILE_H
#define HIRE_MAP_OCTOMAP_FILE_H

#include <string>

namespace hire
{
    /**
     * Reads an OctoMap binary (.bt) file for octomap::OcTree::readBinary, which recurses on
     * whatever bytes it is given (a truncated or corrupt file overflows the stack): the header
     * (magic line, id OcTree, size, res in (0, 10], data) and the whole node stream are checked
     * first. Returns the file's bytes, and its resolution in *resolution when given. Throws
     * InvalidInput naming the file when it is missing, unreadable or not a valid OcTree binary.
     * OccupancyMap::load and loadOctomapWorld (hire/sim/WorldLoader.h) read through it.
     */
    std::string readOctomapBinary(const std::string &path, double *resolution = nullptr);
}  // namespace hire

#endif
