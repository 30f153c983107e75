#include <algorithm>
#include <span>

#include "deltaseek/capability.h"

namespace deltaseek {

Capability sweep_capability(const SceneBundle& bundle, const Robot& robot,
                            const CandidateSet& candidates, Sensor sensor,
                            const VisibilityEngine& actual,
                            const CameraIntrinsics& intrinsics,
                            const SweepProgress& progress) {
    return sweep_capability(bundle,
                            sensor == Sensor::kChassis ? chassis_poses(candidates, robot)
                                                       : wrist_poses(candidates, robot),
                            sensor, actual, intrinsics, progress);
}

Capability sweep_capability(const SceneBundle& bundle, std::vector<SensorPose> poses,
                            Sensor sensor, const VisibilityEngine& actual,
                            const CameraIntrinsics& intrinsics,
                            const SweepProgress& progress) {
    Capability capability;
    capability.sensor = sensor;
    capability.poses = std::move(poses);
    std::vector<Eigen::Isometry3d> cameras;
    cameras.reserve(capability.poses.size());
    for (const SensorPose& pose : capability.poses)
        cameras.push_back(pose.world_from_camera);
    const std::vector<ChangeEvidence> evidence = change_evidence(bundle, actual);
    const CameraModel model = camera_model(intrinsics);
    if (!progress) {
        capability.counts =
            score_evidence(evidence, actual, cameras, model, &capability.stats);
    } else {
        // About 200 updates, each batch large enough to keep every thread busy.
        const std::size_t total = cameras.size();
        const std::size_t batch = std::max<std::size_t>(256, (total + 199) / 200);
        const auto rows = static_cast<Eigen::Index>(evidence.size());
        const auto columns = static_cast<Eigen::Index>(total);
        capability.counts = {Eigen::MatrixXi::Zero(rows, columns),
                             Eigen::MatrixXi::Zero(rows, columns)};
        progress(0, static_cast<std::int64_t>(total));
        for (std::size_t begin = 0; begin < total; begin += batch) {
            const std::size_t size = std::min(batch, total - begin);
            VisibilityStats stats;
            const EvidenceCounts part = score_evidence(
                evidence, actual, std::span(cameras).subspan(begin, size), model, &stats);
            const auto first = static_cast<Eigen::Index>(begin);
            const auto width = static_cast<Eigen::Index>(size);
            capability.counts.visible.middleCols(first, width) = part.visible;
            capability.counts.total.middleCols(first, width) = part.total;
            capability.stats += stats;
            progress(static_cast<std::int64_t>(begin + size),
                     static_cast<std::int64_t>(total));
        }
    }
    capability.visibility = capability.counts.visibility();
    for (int c = 0; c < capability.counts.changes(); ++c) {
        int admissible = 0;
        double best = 0.0;
        for (int p = 0; p < capability.counts.poses(); ++p) {
            if (capability.counts.admissible(c, p)) ++admissible;
            best = std::max(best, capability.visibility(c, p));
        }
        capability.admissible_counts.push_back(admissible);
        capability.best.push_back(best);
    }
    return capability;
}

}  // namespace deltaseek
