#include <cstdio>
#include <string>

#include "deltaseek/reports.h"
#include "text_cells.h"

namespace deltaseek {
namespace {

using textfmt::csv_cell;
using textfmt::fixed;

}  // namespace

std::string visibility_matrix_csv(const std::vector<Capability>& sweeps,
                                  const CandidateSet& candidates, const Robot& robot,
                                  const Scenario& scenario) {
    std::string csv = "sensor,base_x,base_y,base_yaw,posture";
    for (const Change& change : scenario.changes) csv += "," + csv_cell(change.id);
    csv += "\n";
    for (const Capability& capability : sweeps) {
        for (int p = 0; p < static_cast<int>(capability.poses.size()); ++p) {
            const SensorPose& pose = capability.poses[p];
            const BasePose& base = candidates.base_poses[pose.base_pose];
            csv += std::string(to_string(pose.sensor)) + "," + fixed(base.xy.x(), 6) +
                   "," + fixed(base.xy.y(), 6) + "," + fixed(base.yaw, 7) + "," +
                   (pose.posture < 0 ? "" : csv_cell(robot.postures[pose.posture].name));
            for (int c = 0; c < capability.visibility.rows(); ++c) {
                csv += "," + fixed(capability.visibility(c, p), 4);
            }
            csv += "\n";
        }
    }
    return csv;
}

}  // namespace deltaseek
