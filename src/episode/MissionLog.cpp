#include "MissionLog.h"

#include <opencv2/imgcodecs.hpp>

#include "hire/core/FileAccess.h"
#include "hire/episode/Pictures.h"
#include "hire/planners/hire/HIRE.h"

namespace hire::episode
{
    cv::Mat drawPicture(const OccupancyMap &map, const exploration::Explorer &ex,
                        const std::vector<Vec3> &flown, const DynamicObstacles &people,
                        double height)
    {
        PictureLayers layers;
        layers.sliceHeight = height;
        layers.hire = dynamic_cast<const planners::HIRE *>(ex.planner().get());
        layers.planned = ex.currentPath();
        layers.flown = flown;
        layers.people = people;
        return drawTopDown(map, layers);
    }

    /// Through writeFileChecked: cv::imwrite reports no failed write (a full disk).
    void writePng(const std::string &path, const cv::Mat &image)
    {
        std::vector<uchar> png;
        if (!cv::imencode(".png", image, png))
            throw InvalidInput("cannot encode the picture " + path);
        writeFileChecked(path,
                         [&](std::ostream &out) {
                             out.write(reinterpret_cast<const char *>(png.data()),
                                       std::streamsize(png.size()));
                         });
    }

    void writePicture(const std::string &path, const OccupancyMap &map,
                      const exploration::Explorer &ex, const std::vector<Vec3> &flown,
                      const DynamicObstacles &people, double height)
    {
        writePng(path, drawPicture(map, ex, flown, people, height));
    }

    void writeTrajectory(const std::string &path, const std::vector<TrajectorySample> &rows)
    {
        writeFileChecked(path,
                         [&](std::ostream &out)
                         {
                             out << "t,x,y,z,yaw,vx,vy,vz\n";
                             for (const auto &s : rows)
                                 out << s[0] << ',' << s[1] << ',' << s[2] << ',' << s[3] << ','
                                     << s[4] << ',' << s[5] << ',' << s[6] << ',' << s[7] << '\n';
                         });
    }

    void writePeople(const std::string &path, const std::vector<PersonSample> &rows)
    {
        writeFileChecked(path,
                         [&](std::ostream &out)
                         {
                             out << "t,id,x,y,z,tracked\n";
                             for (const auto &r : rows)
                                 out << r[0] << ',' << int(r[1]) << ',' << r[2] << ',' << r[3]
                                     << ',' << r[4] << ',' << int(r[5]) << '\n';
                         });
    }

    void writeIterations(const std::string &path,
                         const std::vector<exploration::IterationRecord> &records)
    {
        writeFileChecked(
            path,
            [&](std::ostream &out)
            {
                out << "time_s,reason,status,planner_ms,trajectory_ms,spline,reselections,"
                       "goal_x,goal_y,goal_z,goal_gain_m3,gained_m3,flown_m,backtrack_m\n";
                for (const auto &r : records)
                    out << r.time << ',' << exploration::toString(r.reason) << ',' << r.status()
                        << ',' << r.plannerMs << ',' << r.trajectoryMs << ',' << int(r.spline)
                        << ',' << r.reselections << ',' << r.goal.x() << ',' << r.goal.y() << ','
                        << r.goal.z() << ',' << r.goalGain << ',' << r.gainedVolume << ','
                        << r.flownLength << ',' << r.backtrackLength << '\n';
            });
    }

    void writeProgress(const std::string &path, const std::vector<ProgressSample> &samples)
    {
        writeFileChecked(path,
                         [&](std::ostream &out)
                         {
                             out << "time_s,coverage,explored_volume_m3,trajectory_length_m\n";
                             for (const auto &p : samples)
                                 out << p.time << ',' << p.coverage << ',' << p.exploredVolume
                                     << ',' << p.trajectoryLength << '\n';
                         });
    }
}  // namespace hire::episode
