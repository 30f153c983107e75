#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "deltaseek/candidate_poses.h"
#include "deltaseek/robot.h"
#include "deltaseek/scene_bundle.h"
#include "deltaseek/sensor_poses.h"
#include "deltaseek/visibility.h"

namespace deltaseek {

// What a camera must see to observe one change (docs/model.md §5): one target, or
// two for `displaced` (the actual element and the vacated nominal one, V the larger).
// Targets are element_target_samples(): a box's 54 samples, or a mesh's surface samples.
struct ChangeEvidence {
    std::string change_id;
    std::vector<kernels::TargetSamples> targets;
};

// Evidence of every change of the bundle's scenario, in scenario order, against
// `actual`, the engine built over bundle.actual:
//   unexpected, rotated, resized: the actual element, occluders = actual minus it
//     (a mesh element stays among its own occluders, see mesh_samples.h);
//   missing: the nominal element (its box, or its nominal mesh), occluders = the whole
//     actual scene;
//   displaced: both of the above.
std::vector<ChangeEvidence> change_evidence(const SceneBundle& bundle,
                                            const VisibilityEngine& actual);

// V(change, pose) for every change (rows) and camera (columns): the largest visible
// share over the change's targets.
Eigen::MatrixXd evidence_visibility(const std::vector<ChangeEvidence>& evidence,
                                    const VisibilityEngine& actual,
                                    std::span<const Eigen::Isometry3d> cameras,
                                    const kernels::CameraModel& camera,
                                    kernels::KernelStats* stats = nullptr);

// The exhaustive capability of one embodiment: for each change, how many distinct
// poses observe it admissibly (|Q_e|), and the best V.
struct Capability {
    Sensor sensor = Sensor::kChassis;
    std::vector<SensorPose> poses;       // the distinct poses, columns of `visibility`
    Eigen::MatrixXd visibility;          // changes x poses
    std::vector<int> admissible_counts;  // per change, scenario order
    std::vector<double> best;            // per change
    kernels::KernelStats stats;
};

// Poses done so far and in all, for a progress display.
using SweepProgress = std::function<void(std::int64_t done, std::int64_t total)>;

// `progress`, when set, is called on the calling thread (never from a worker) after
// each batch of poses (first with done == 0, last with done == total); the poses are then
// traced in batches of at least 256, which changes neither the counts nor V (each
// pose's column is computed on its own) and sums the kernel statistics over the
// batches. Unset (the default), all poses go to the kernel at once.
Capability sweep_capability(const SceneBundle& bundle, const Robot& robot,
                            const CandidateSet& candidates, Sensor sensor,
                            const VisibilityEngine& actual,
                            const CameraIntrinsics& intrinsics,
                            const SweepProgress& progress = {});

}  // namespace deltaseek
