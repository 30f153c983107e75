#pragma once

#include <string>
#include <vector>

#include "deltaseek/candidate_poses.h"
#include "deltaseek/envelope.h"
#include "deltaseek/robot.h"
#include "deltaseek/sensor_poses.h"

namespace deltaseek {

// JSON documents of the command-line contract (README "Usage"), two-space
// indented, numbers rounded to fixed decimals so the bytes do not depend on
// anything but the inputs.
std::string poses_json(const CandidateSet& candidates, const Robot& robot,
                       const std::vector<SensorPose>& chassis,
                       const std::vector<SensorPose>& wrist);

std::string envelope_json(const EnvelopeReport& report);

}  // namespace deltaseek
