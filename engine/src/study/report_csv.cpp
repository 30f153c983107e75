#include <cstdio>
#include <string>

#include "deltaseek/reports.h"

namespace deltaseek {
namespace {

// CSV cells: ids may hold commas or quotes (IFC names do), so quote when needed.
std::string cell(const std::string& text) {
    if (text.find_first_of(",\"\n") == std::string::npos) return text;
    std::string quoted = "\"";
    for (const char c : text) {
        if (c == '"') quoted += '"';
        quoted += c;
    }
    return quoted + "\"";
}

std::string fixed(double value, int digits) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.*f", digits, value);
    return buffer;
}

}  // namespace

std::string visibility_matrix_csv(const std::vector<Capability>& sweeps,
                                  const CandidateSet& candidates, const Robot& robot,
                                  const Scenario& scenario) {
    std::string csv = "sensor,base_x,base_y,base_yaw,posture";
    for (const Change& change : scenario.changes) csv += "," + cell(change.id);
    csv += "\n";
    for (const Capability& capability : sweeps) {
        for (int p = 0; p < static_cast<int>(capability.poses.size()); ++p) {
            const SensorPose& pose = capability.poses[p];
            const BasePose& base = candidates.base_poses[pose.base_pose];
            csv += std::string(to_string(pose.sensor)) + "," + fixed(base.xy.x(), 6) +
                   "," + fixed(base.xy.y(), 6) + "," + fixed(base.yaw, 7) + "," +
                   (pose.posture < 0 ? "" : cell(robot.postures[pose.posture].name));
            for (int c = 0; c < capability.visibility.rows(); ++c) {
                csv += "," + fixed(capability.visibility(c, p), 4);
            }
            csv += "\n";
        }
    }
    return csv;
}

}  // namespace deltaseek
