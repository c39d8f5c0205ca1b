#ifndef HIRE_EPISODE_PICTURES_H
#define HIRE_EPISODE_PICTURES_H

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "hire/core/DynamicObstacle.h"
#include "hire/map/OccupancyMap.h"
#include "hire/planners/hire/HIRE.h"

namespace hire::episode
{
    /// What a top-down picture shows besides the map slice.
    struct PictureLayers
    {
        double sliceHeight{1.0};              ///< z of the map slice (m)
        const planners::HIRE *hire{nullptr};  ///< roadmap and frontier circles, when HIRE plans
        std::vector<Vec3> planned;            ///< path being flown
        std::vector<Vec3> flown;              ///< trajectory so far
        DynamicObstacles people;
        int pixelsPerVoxel{3};
    };

    /// Top-down picture: slice of the map (free white, occupied black, unknown grey), roadmap
    /// edges and nodes (blue), frontier circles (magenta), flown path (red), planned path (green),
    /// people (orange). North (+y) is up.
    cv::Mat drawTopDown(const OccupancyMap &map, const PictureLayers &layers);

    /// Coverage over simulated time as a line chart image.
    cv::Mat drawCoverageChart(const std::vector<std::pair<double, double>> &timeCoverage,
                              int width = 640, int height = 360);
}  // namespace hire::episode

#endif
