#include "deltaseek/planner_visibility.h"

#include <vector>

namespace deltaseek {

Eigen::MatrixXd PlannerVisibility::of(Configuration configuration) const {
    switch (configuration) {
        case Configuration::kChassis:
            return chassis;
        case Configuration::kWrist:
            return wrist;
        case Configuration::kBoth:
            break;
    }
    return chassis.cwiseMax(wrist);
}

PlannerVisibility planner_visibility(const Scene& nominal, const PoseSet& poses,
                                     const CameraIntrinsics& intrinsics,
                                     const VisibilityOptions& options) {
    const VisibilityEngine engine(nominal, options);
    std::vector<kernels::TargetSamples> targets;
    for (int e = 0; e < engine.element_count(); ++e)
        targets.push_back(engine.element_samples(e));
    const kernels::CameraModel camera = camera_model(intrinsics);
    const kernels::CountMatrix chassis =
        engine.visible_samples(targets, poses.cameras(Sensor::kChassis), camera);
    const kernels::CountMatrix wrist =
        engine.visible_samples(targets, poses.cameras(Sensor::kWrist), camera);

    PlannerVisibility v;
    const int elements = static_cast<int>(targets.size());
    const int viewpoints = static_cast<int>(poses.viewpoints.size());
    v.chassis = Eigen::MatrixXd::Zero(elements, viewpoints);
    v.wrist = Eigen::MatrixXd::Zero(elements, viewpoints);
    for (int i = 0; i < viewpoints; ++i) {
        const int chassis_column = poses.column(Sensor::kChassis, i);
        const int wrist_column = poses.column(Sensor::kWrist, i);
        for (int e = 0; e < elements; ++e) {
            const double total = static_cast<double>(targets[e].points.size());
            v.chassis(e, i) = chassis(e, chassis_column) / total;
            if (wrist_column >= 0) v.wrist(e, i) = wrist(e, wrist_column) / total;
        }
    }
    return v;
}

}  // namespace deltaseek
