#pragma once

#include <Eigen/Core>

#include "deltaseek/configuration.h"
#include "deltaseek/pose_set.h"
#include "deltaseek/robot.h"
#include "deltaseek/scene.h"
#include "deltaseek/visibility.h"

namespace deltaseek {

// What the planner knows (docs/model.md §7): V of every nominal element (rows, scene
// order) from every viewpoint (columns, PoseSet::viewpoints order), per camera, on the
// nominal model only. A viewpoint whose wrist camera was left out (too low) has wrist
// V 0.
struct PlannerVisibility {
    Eigen::MatrixXd chassis;
    Eigen::MatrixXd wrist;

    // The matrix a route of this configuration plans with: one camera's, or for kBoth
    // the larger of the two at each entry.
    Eigen::MatrixXd of(Configuration configuration) const;
};

PlannerVisibility planner_visibility(const Scene& nominal, const PoseSet& poses,
                                     const CameraIntrinsics& camera,
                                     const VisibilityOptions& options = {});

}  // namespace deltaseek
