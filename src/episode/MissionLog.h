#ifndef HIRE_EPISODE_MISSION_LOG_H
#define HIRE_EPISODE_MISSION_LOG_H

// Internal to hire_episode (not installed): what runEpisode records and writes.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/videoio.hpp>

#include "hire/episode/Episode.h"
#include "hire/episode/Pictures.h"
#include "hire/exploration/Explorer.h"
#include "hire/sim/UavModel.h"
#include "hire/sim/World.h"

namespace hire::episode
{
    using TrajectorySample = std::array<double, 8>;  ///< t, x, y, z, yaw, vx, vy, vz
    /// t, id, x, y, z, tracked (0: ground truth, 1: the explorer's track).
    using PersonSample = std::array<double, 6>;

    /// The episode's files and pictures (MissionLog.cpp).
    cv::Mat drawPicture(const OccupancyMap &map, const exploration::Explorer &ex,
                        const std::vector<Vec3> &flown, const DynamicObstacles &people,
                        double height);
    void writePng(const std::string &path, const cv::Mat &image);
    void writePicture(const std::string &path, const OccupancyMap &map,
                      const exploration::Explorer &ex, const std::vector<Vec3> &flown,
                      const DynamicObstacles &people, double height);
    void writeTrajectory(const std::string &path, const std::vector<TrajectorySample> &rows);
    void writePeople(const std::string &path, const std::vector<PersonSample> &rows);
    void writeIterations(const std::string &path,
                         const std::vector<exploration::IterationRecord> &records);
    void writeProgress(const std::string &path, const std::vector<ProgressSample> &samples);

    /// What a mission records as it flies: the trajectory, the people, the progress curve
    /// and its milestones, the pictures and the video.
    class MissionLog
    {
    public:
        MissionLog(const EpisodeConfig &cfg, const ProgressCallback &onProgress, const Vec3 &start)
            : cfg_(cfg), onProgress_(onProgress), flown_{start}, nextPicture_(cfg.pictureEvery)
        {
        }

        /// At every control step: the robot's state, the people as they are and as tracked.
        void control(double t, const sim::UavModel &uav, const sim::World &world,
                     const exploration::Explorer &explorer)
        {
            const Vec3 v = uav.velocity();
            samples_.push_back({t, uav.position().x(), uav.position().y(), uav.position().z(),
                                uav.yaw(), v.x(), v.y(), v.z()});
            if ((uav.position() - flown_.back()).norm() > 0.05)
                flown_.push_back(uav.position());
            if (world.people.empty())
                return;
            const DynamicObstacles truthNow = world.peopleAt(t);
            for (std::size_t k = 0; k < truthNow.size(); ++k)
                people_.push_back({t, double(k), truthNow[k].position.x(), truthNow[k].position.y(),
                                   truthNow[k].position.z(), 0.0});
            for (const DynamicObstacle &p : explorer.people().people())
            {
                const Vec3 c = p.predict(t);
                people_.push_back({t, double(p.id), c.x(), c.y(), c.z(), 1.0});
            }
        }

        void progress(const ProgressSample &s)
        {
            for (std::size_t k = 0; k < reached_.size(); ++k)
            {
                if (!reached_[k] && s.coverage >= kCoverageMilestones[k])
                    reached_[k] = s.time;
                if (!viewableReached_[k] && s.viewableCoverage >= kCoverageMilestones[k])
                    viewableReached_[k] = s.time;
            }
            progress_.push_back(s);
            if (onProgress_)
                onProgress_(s, cfg_.timeLimit);
        }

        /// The periodic map pictures and video frames due at t (when writing).
        void draw(double t, const OccupancyMap &map, const exploration::Explorer &explorer,
                  const sim::World &world, double height)
        {
            if (cfg_.pictures && cfg_.pictureEvery > 0 && t >= nextPicture_)
            {
                nextPicture_ += cfg_.pictureEvery;
                char name[64];
                std::snprintf(name, sizeof name, "/map_%04d.png", picture_++);
                writePicture(cfg_.outDir + name, map, explorer, flown_, world.peopleAt(t), height);
            }
            if (cfg_.videoEvery <= 0 || t < nextFrame_)
                return;
            nextFrame_ += cfg_.videoEvery;
            const cv::Mat frame = drawPicture(map, explorer, flown_, world.peopleAt(t), height);
            if (!video_.isOpened() && !video_.open(cfg_.outDir + "/exploration.avi",
                                                   cv::VideoWriter::fourcc('M', 'J', 'P', 'G'),
                                                   cfg_.videoFps, frame.size()))
                throw InvalidInput("cannot write " + cfg_.outDir + "/exploration.avi");
            video_.write(frame);
        }

        /// time_to_coverage_s / time_to_viewable_coverage_s.
        nlohmann::json milestones(bool viewable) const
        {
            const auto &times = viewable ? viewableReached_ : reached_;
            nlohmann::json out;
            for (std::size_t k = 0; k < times.size(); ++k)
            {
                char key[16];
                std::snprintf(key, sizeof key, "%.2g", kCoverageMilestones[k]);
                out[key] = times[k] ? nlohmann::json(*times[k]) : nlohmann::json(nullptr);
            }
            return out;
        }

        /// The files of the log into cfg.outDir (the summary and the map are the caller's).
        void write(const sim::World &world, const exploration::Explorer &explorer,
                   const OccupancyMap &map, double endTime)
        {
            const std::string &dir = cfg_.outDir;
            writeTrajectory(dir + "/trajectory.csv", samples_);
            if (!world.people.empty())
                writePeople(dir + "/people.csv", people_);
            writeIterations(dir + "/iterations.csv", explorer.iterations());
            writeProgress(dir + "/progress.csv", progress_);
            if (video_.isOpened())
            {
                // cv::VideoWriter reports no failed write; an empty file at least is caught.
                video_.release();
                std::error_code ec;
                if (std::filesystem::file_size(dir + "/exploration.avi", ec) == 0 || ec)
                    throw InvalidInput("writing '" + dir + "/exploration.avi' failed");
            }
            if (!cfg_.pictures)
                return;
            writePicture(dir + "/map.png", map, explorer, flown_, world.peopleAt(endTime),
                         world.start.z());
            std::vector<std::pair<double, double>> tc;
            for (const auto &p : progress_)
                tc.emplace_back(p.time, p.coverage);
            writePng(dir + "/coverage.png", drawCoverageChart(tc));
        }

        const std::vector<ProgressSample> &progressSamples() const { return progress_; }

    private:
        const EpisodeConfig &cfg_;
        const ProgressCallback &onProgress_;
        std::vector<Vec3> flown_;
        std::vector<TrajectorySample> samples_;
        std::vector<PersonSample> people_;  // the people's tracks
        std::vector<ProgressSample> progress_;
        std::array<std::optional<double>, kCoverageMilestones.size()> reached_, viewableReached_;
        double nextPicture_{0.0}, nextFrame_{0.0};
        int picture_{0};
        cv::VideoWriter video_;
    };

}  // namespace hire::episode

#endif
