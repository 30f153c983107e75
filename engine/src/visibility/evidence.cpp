#include <algorithm>
#include <span>
#include <unordered_map>

#include "deltaseek/capability.h"

namespace deltaseek {
namespace {

// The vacated (or removed) nominal element, box or mesh: nothing of it stands in the
// actual scene, so every actual element may block it (excluded geometry -1). A mesh's
// file is the one the actual engine has read (a displaced element keeps its file).
kernels::TargetSamples vacated_samples(const Scene& nominal, const std::string& id,
                                       const VisibilityEngine& actual) {
    const Element& element = *nominal.find(id);
    const TriangleMesh* file = element.geometry.type == GeometryType::kMesh
                                   ? &actual.mesh_file(element.geometry.mesh_file)
                                   : nullptr;
    return element_target_samples(element, -1, file);
}

}  // namespace

std::vector<ChangeEvidence> change_evidence(const SceneBundle& bundle,
                                            const VisibilityEngine& actual) {
    std::unordered_map<std::string, int> actual_index;
    for (int i = 0; i < static_cast<int>(bundle.actual.elements.size()); ++i) {
        actual_index.emplace(bundle.actual.elements[i].id, i);
    }
    std::vector<ChangeEvidence> evidence;
    for (const Change& change : bundle.scenario.changes) {
        ChangeEvidence e;
        e.change_id = change.id;
        if (change.type != ChangeType::kMissing) {
            e.targets.push_back(actual.element_samples(actual_index.at(change.target)));
        }
        if (change.type == ChangeType::kMissing ||
            change.type == ChangeType::kDisplaced) {
            e.targets.push_back(vacated_samples(bundle.nominal, change.target, actual));
        }
        evidence.push_back(std::move(e));
    }
    return evidence;
}

Eigen::MatrixXd evidence_visibility(const std::vector<ChangeEvidence>& evidence,
                                    const VisibilityEngine& actual,
                                    std::span<const Eigen::Isometry3d> cameras,
                                    const kernels::CameraModel& camera,
                                    kernels::KernelStats* stats) {
    std::vector<kernels::TargetSamples> targets;
    for (const ChangeEvidence& e : evidence) {
        targets.insert(targets.end(), e.targets.begin(), e.targets.end());
    }
    const kernels::CountMatrix counts =
        actual.visible_samples(targets, cameras, camera, stats);
    Eigen::MatrixXd visibility = Eigen::MatrixXd::Zero(evidence.size(), cameras.size());
    int row = 0;
    for (int c = 0; c < static_cast<int>(evidence.size()); ++c) {
        for (const kernels::TargetSamples& target : evidence[c].targets) {
            const double total = static_cast<double>(target.points.size());
            for (int p = 0; p < static_cast<int>(cameras.size()); ++p) {
                visibility(c, p) = std::max(visibility(c, p), counts(row, p) / total);
            }
            ++row;
        }
    }
    return visibility;
}

Capability sweep_capability(const SceneBundle& bundle, const Robot& robot,
                            const CandidateSet& candidates, Sensor sensor,
                            const VisibilityEngine& actual,
                            const CameraIntrinsics& intrinsics,
                            const SweepProgress& progress) {
    Capability capability;
    capability.sensor = sensor;
    capability.poses = sensor == Sensor::kChassis ? chassis_poses(candidates, robot)
                                                  : wrist_poses(candidates, robot);
    std::vector<Eigen::Isometry3d> cameras;
    cameras.reserve(capability.poses.size());
    for (const SensorPose& pose : capability.poses)
        cameras.push_back(pose.world_from_camera);
    const std::vector<ChangeEvidence> evidence = change_evidence(bundle, actual);
    const kernels::CameraModel model = camera_model(intrinsics);
    if (!progress) {
        capability.visibility =
            evidence_visibility(evidence, actual, cameras, model, &capability.stats);
    } else {
        // About 200 updates, each batch large enough to keep every thread busy.
        const std::size_t total = cameras.size();
        const std::size_t batch = std::max<std::size_t>(256, (total + 199) / 200);
        capability.visibility = Eigen::MatrixXd::Zero(evidence.size(), total);
        progress(0, static_cast<std::int64_t>(total));
        for (std::size_t begin = 0; begin < total; begin += batch) {
            const std::size_t size = std::min(batch, total - begin);
            kernels::KernelStats stats;
            capability.visibility.middleCols(static_cast<Eigen::Index>(begin),
                                             static_cast<Eigen::Index>(size)) =
                evidence_visibility(evidence, actual,
                                    std::span(cameras).subspan(begin, size), model,
                                    &stats);
            capability.stats.candidate_samples += stats.candidate_samples;
            capability.stats.surviving_samples += stats.surviving_samples;
            capability.stats.rays += stats.rays;
            capability.stats.rejected_targets += stats.rejected_targets;
            progress(static_cast<std::int64_t>(begin + size),
                     static_cast<std::int64_t>(total));
        }
    }
    for (int c = 0; c < capability.visibility.rows(); ++c) {
        int admissible = 0;
        double best = 0.0;
        for (int p = 0; p < capability.visibility.cols(); ++p) {
            const double v = capability.visibility(c, p);
            if (is_admissible(v)) ++admissible;
            best = std::max(best, v);
        }
        capability.admissible_counts.push_back(admissible);
        capability.best.push_back(best);
    }
    return capability;
}

}  // namespace deltaseek
