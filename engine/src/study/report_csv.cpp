#include <cstdio>
#include <string>

#include "deltaseek/reports.h"
#include "text_cells.h"

namespace deltaseek {
namespace {

using textfmt::csv_cell;
using textfmt::fixed;

}  // namespace

std::string visibility_matrix_header(const Scenario& scenario) {
    std::string csv = "sensor,base_x,base_y,base_yaw,posture";
    for (const Change& change : scenario.changes) csv += "," + csv_cell(change.id);
    csv += "\n";
    return csv;
}

std::string visibility_matrix_rows(std::span<const SensorPose> poses,
                                   const EvidenceCounts& counts,
                                   const CandidateSet& candidates, const Robot& robot) {
    std::string csv;
    for (int p = 0; p < static_cast<int>(poses.size()); ++p) {
        const SensorPose& pose = poses[p];
        const BasePose& base = candidates.base_pose(pose.base_pose);
        csv += std::string(to_string(pose.sensor)) + "," + fixed(base.xy.x(), 6) + "," +
               fixed(base.xy.y(), 6) + "," + fixed(base.yaw, 7) + "," +
               (pose.posture < 0 ? "" : csv_cell(robot.postures[pose.posture].name));
        for (int c = 0; c < counts.changes(); ++c) {
            csv += "," + fixed(counts.visibility(c, p), 4);
        }
        csv += "\n";
    }
    return csv;
}

std::string visibility_matrix_csv(const std::vector<Capability>& sweeps,
                                  const CandidateSet& candidates, const Robot& robot,
                                  const Scenario& scenario) {
    std::string csv = visibility_matrix_header(scenario);
    for (const Capability& capability : sweeps) {
        csv += visibility_matrix_rows(capability.poses, capability.counts, candidates,
                                      robot);
    }
    return csv;
}

}  // namespace deltaseek
