#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "deltaseek/candidate_poses.h"
#include "deltaseek/change_scoring.h"
#include "deltaseek/robot.h"
#include "deltaseek/scene_bundle.h"
#include "deltaseek/sensor_poses.h"
#include "deltaseek/visibility.h"
#include "deltaseek/visibility_types.h"

namespace deltaseek {

// The exhaustive capability of one embodiment: for each change, how many distinct
// poses observe it admissibly (|Q_e|), and the best V.
struct Capability {
    Sensor sensor = Sensor::kChassis;
    std::vector<SensorPose> poses;       // the distinct poses, columns of `counts`
    EvidenceCounts counts;               // changes x poses, exact
    Eigen::MatrixXd visibility;          // counts.visibility(), the ratio view
    std::vector<int> admissible_counts;  // per change, scenario order
    std::vector<double> best;            // per change
    VisibilityStats stats;
};

// Poses done so far and in all, for a progress display.
using SweepProgress = std::function<void(std::int64_t done, std::int64_t total)>;

// `progress`, when set, is called on the calling thread (never from a worker) after
// each batch of poses (first with done == 0, last with done == total); the poses are then
// traced in batches of at least 256, which changes neither the counts nor V (each
// pose's column is computed on its own) and sums the kernel statistics over the
// batches. Unset (the default), all poses go to the kernel at once.
Capability sweep_capability(const SceneBundle& bundle, std::vector<SensorPose> poses,
                            Sensor sensor, const VisibilityEngine& actual,
                            const CameraIntrinsics& intrinsics,
                            const SweepProgress& progress = {});

// The same over the candidates' chassis_poses() or wrist_poses().
Capability sweep_capability(const SceneBundle& bundle, const Robot& robot,
                            const CandidateSet& candidates, Sensor sensor,
                            const VisibilityEngine& actual,
                            const CameraIntrinsics& intrinsics,
                            const SweepProgress& progress = {});

}  // namespace deltaseek
