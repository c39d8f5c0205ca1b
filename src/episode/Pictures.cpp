#include "hire/episode/Pictures.h"

#include <algorithm>
#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "hire/episode/Episode.h"

namespace hire::episode
{
    namespace
    {
        const cv::Scalar kFree(255, 255, 255), kOccupied(30, 30, 30), kUnknown(170, 170, 170);
        const cv::Scalar kRoadmap(230, 160, 60), kFrontier(200, 0, 200), kFlown(0, 0, 220),
            kPlanned(0, 170, 0), kPerson(0, 140, 255);

        /// Maps world (x, y) to picture pixels: column from x, row from y flipped so +y is up.
        struct Frame
        {
            Frame(const OccupancyMap &map, int ppv)
                : min(map.bounds().min()), res(map.resolution()), ppv(ppv)
            {
                const Eigen::Vector3i n = map.gridSize();
                width = n.x() * ppv;
                height = n.y() * ppv;
            }
            cv::Point px(const Vec3 &p) const
            {
                return cv::Point(int((p.x() - min.x()) / res * ppv),
                                 height - 1 - int((p.y() - min.y()) / res * ppv));
            }
            Vec3 min;
            double res;
            int ppv, width{0}, height{0};
        };
    }  // namespace

    cv::Mat drawTopDown(const OccupancyMap &map, const PictureLayers &layers)
    {
        const Frame f(map, std::max(1, layers.pixelsPerVoxel));
        cv::Mat img(f.height, f.width, CV_8UC3, kUnknown);
        const Eigen::Vector3i n = map.gridSize();
        Eigen::Vector3i idx;
        if (!map.toIndex(Vec3(map.bounds().min().x(), map.bounds().min().y(), layers.sliceHeight),
                         idx))
            idx.z() = n.z() / 2;
        const int z = idx.z();
        for (int y = 0; y < n.y(); ++y)
            for (int x = 0; x < n.x(); ++x)
            {
                const VoxelState s = map.stateAt(Eigen::Vector3i(x, y, z));
                if (s == VoxelState::Unknown)
                    continue;
                const int row = f.height - (y + 1) * f.ppv;
                cv::rectangle(img, cv::Rect(x * f.ppv, row, f.ppv, f.ppv),
                              s == VoxelState::Free ? kFree : kOccupied, cv::FILLED);
            }
        if (layers.hire != nullptr)
        {
            const auto &rm = layers.hire->roadmap();
            for (auto [it, end] = boost::edges(rm.graph()); it != end; ++it)
                cv::line(img, f.px(rm.node(boost::source(*it, rm.graph())).position),
                         f.px(rm.node(boost::target(*it, rm.graph())).position), kRoadmap, 1,
                         cv::LINE_AA);
            for (std::size_t i = 0; i < rm.nodeCount(); ++i)
                if (rm.node(i).alive)
                    cv::circle(img, f.px(rm.node(i).position), 2, kRoadmap, cv::FILLED);
            for (const auto &fr : layers.hire->frontiers())
                cv::circle(img, f.px(fr.center), std::max(1, int(fr.radius / f.res * f.ppv)),
                           kFrontier, 1, cv::LINE_AA);
        }
        for (std::size_t i = 1; i < layers.flown.size(); ++i)
            cv::line(img, f.px(layers.flown[i - 1]), f.px(layers.flown[i]), kFlown, 2, cv::LINE_AA);
        for (std::size_t i = 1; i < layers.planned.size(); ++i)
            cv::line(img, f.px(layers.planned[i - 1]), f.px(layers.planned[i]), kPlanned, 2,
                     cv::LINE_AA);
        for (const DynamicObstacle &p : layers.people)
        {
            const Vec3 h = 0.5 * p.size;
            cv::rectangle(img,
                          cv::Rect(f.px(p.position + Vec3(-h.x(), h.y(), 0)),
                                   f.px(p.position + Vec3(h.x(), -h.y(), 0))),
                          kPerson, cv::FILLED);
        }
        return img;
    }

    cv::Mat drawCoverageChart(const std::vector<std::pair<double, double>> &tc, int width,
                              int height)
    {
        cv::Mat img(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
        const int left = 50, bottom = 30, top = 10, right = 10;
        const double tMax = tc.empty() ? 1.0 : std::max(1.0, tc.back().first);
        auto px = [&](double t, double c)
        {
            return cv::Point(
                left + int((width - left - right) * t / tMax),
                height - bottom - int((height - top - bottom) * std::clamp(c, 0.0, 1.0)));
        };
        cv::rectangle(img, px(0, 1), px(tMax, 0), cv::Scalar(0, 0, 0), 1);
        for (double c : kCoverageMilestones)
            cv::line(img, px(0, c), px(tMax, c), cv::Scalar(210, 210, 210), 1);
        for (std::size_t i = 1; i < tc.size(); ++i)
            cv::line(img, px(tc[i - 1].first, tc[i - 1].second), px(tc[i].first, tc[i].second),
                     kFlown, 2, cv::LINE_AA);
        char label[64];
        std::snprintf(label, sizeof label, "coverage vs time (0..%.0f s)", tMax);
        cv::putText(img, label, cv::Point(left + 5, top + 15), cv::FONT_HERSHEY_SIMPLEX, 0.45,
                    cv::Scalar(0, 0, 0));
        cv::putText(img, "1.0", cv::Point(5, top + 5), cv::FONT_HERSHEY_SIMPLEX, 0.4,
                    cv::Scalar(0, 0, 0));
        cv::putText(img, "0", cv::Point(30, height - bottom), cv::FONT_HERSHEY_SIMPLEX, 0.4,
                    cv::Scalar(0, 0, 0));
        return img;
    }
}  // namespace hire::episode
