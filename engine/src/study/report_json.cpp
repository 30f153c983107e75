#include "deltaseek/reports.h"

#include <nlohmann/json.hpp>

#include "deltaseek/pose.h"
#include "study/json_numbers.h"

namespace deltaseek {

using json = nlohmann::ordered_json;
using jsonfmt::rounded;

namespace {

json pose_entry(const SensorPose& pose, const CandidateSet& candidates, const Robot& robot) {
    const BasePose& base = candidates.base_poses[pose.base_pose];
    json entry;
    entry["sensor"] = to_string(pose.sensor);
    entry["base"] = {rounded(base.xy.x()), rounded(base.xy.y()), rounded(base.yaw, 7)};
    entry["posture"] = pose.posture < 0 ? json(nullptr) : json(robot.postures[pose.posture].name);
    const Pose p = pose_from_isometry(pose.world_from_camera);
    entry["xyz"] = rounded(p.xyz);
    entry["rpy"] = rounded(p.rpy);
    return entry;
}

json envelope_entry(const CameraEnvelope& e) {
    return {{"posture", e.name},          {"height", rounded(e.height, 4)},
            {"pitch", rounded(e.pitch, 4)}, {"reach", rounded(e.reach, 4)},
            {"numeric_reach", rounded(e.numeric_reach, 4)}};
}

}  // namespace

std::string poses_json(const CandidateSet& candidates, const Robot& robot,
                       const std::vector<SensorPose>& chassis,
                       const std::vector<SensorPose>& wrist) {
    json doc;
    doc["positions"] = candidates.positions.size();
    doc["base_poses"] = candidates.base_poses.size();
    doc["sensor_poses"] = {{"chassis", chassis.size()}, {"wrist", wrist.size()}};
    doc["grid_origin"] = rounded(candidates.grid_origin);
    doc["start"] = candidates.start_position < 0 ? json(nullptr) : rounded(candidates.start());
    json poses = json::array();
    for (const SensorPose& p : chassis) poses.push_back(pose_entry(p, candidates, robot));
    for (const SensorPose& p : wrist) poses.push_back(pose_entry(p, candidates, robot));
    doc["poses"] = std::move(poses);
    return doc.dump(2) + "\n";
}

std::string envelope_json(const EnvelopeReport& report) {
    json doc;
    doc["far"] = rounded(report.far, 4);
    doc["ceiling"] = report.ceiling ? json(rounded(*report.ceiling, 4)) : json(nullptr);
    doc["chassis"] = {{"height", rounded(report.chassis.height, 4)},
                      {"pitch", rounded(report.chassis.pitch, 4)},
                      {"reach", rounded(report.chassis.reach, 4)},
                      {"numeric_reach", rounded(report.chassis.numeric_reach, 4)}};
    json wrist = json::array();
    for (const CameraEnvelope& e : report.wrist) wrist.push_back(envelope_entry(e));
    doc["wrist"] = std::move(wrist);
    doc["wrist_reach"] = rounded(report.wrist_reach, 4);
    doc["band"] = report.band ? json(rounded(*report.band, 4)) : json(nullptr);
    doc["numeric_max_error"] = rounded(report.numeric_max_error, 6);
    json changes = json::array();
    for (const HeightChange& h : report.height_changes) {
        changes.push_back({{"id", h.id},
                           {"bottom", rounded(h.bottom, 4)},
                           {"above_chassis", rounded(h.above_chassis, 4)}});
    }
    doc["height_changes"] = std::move(changes);
    return doc.dump(2) + "\n";
}

}  // namespace deltaseek
