#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "deltaseek/robot.h"
#include "deltaseek/scene_bundle.h"
#include "deltaseek/visibility.h"
#include "deltaseek/visibility_types.h"

namespace deltaseek {

// What a camera must see to observe one change (docs/model.md §5): one target, or
// two for `displaced` (the actual element and the vacated nominal one, V the larger).
// Targets are element_target_samples(): a box's 54 samples, or a mesh's surface samples.
struct ChangeEvidence {
    std::string change_id;
    std::vector<SurfaceSamples> targets;
};

// Evidence of every change of the bundle's scenario, in scenario order, against
// `actual`, the engine built over bundle.actual (ArgumentError when it is not: an
// element a change names is not in `actual`, or `actual` has another element count):
//   unexpected, rotated, resized: the actual element, occluders = actual minus it
//     (a mesh element stays among its own occluders, see mesh_samples.h);
//   missing: the nominal element (its box, or its nominal mesh), occluders = the whole
//     actual scene;
//   displaced: both of the above.
std::vector<ChangeEvidence> change_evidence(const SceneBundle& bundle,
                                            const VisibilityEngine& actual);

// V >= 0.05 exactly, on counts: 20 * visible >= total (3 of a box's 54 samples).
bool is_admissible_count(int visible, int total);

// Exact evidence of each change (rows) from each camera pose (columns): the visible
// samples and the samples in all of the target with the largest V at that pose (for
// `displaced` the actual or the vacated box; on a tie the first, the actual one).
// V is their ratio, a view; admissibility is decided on the integers.
struct EvidenceCounts {
    Eigen::MatrixXi visible;  // changes x poses
    Eigen::MatrixXi total;    // changes x poses; 0 only for a change with no target

    int changes() const { return static_cast<int>(visible.rows()); }
    int poses() const { return static_cast<int>(visible.cols()); }
    // visible / total, 0 when total is 0. ArgumentError "change: 8 is out of range
    // [0, 8)" (or "pose: ...") for an index outside the matrix.
    double visibility(std::int64_t change, std::int64_t pose) const;
    bool admissible(std::int64_t change, std::int64_t pose) const;
    // The changes x poses matrix of visibility(c, p).
    Eigen::MatrixXd visibility() const;
};

// Scores any batch of world-frame camera poses (body frame: +x optical axis, +y left,
// +z up) against `evidence`, with one kernel call. Throws std::runtime_error naming the
// kernel status when the kernel refuses the input.
EvidenceCounts score_evidence(const std::vector<ChangeEvidence>& evidence,
                              const VisibilityEngine& actual,
                              std::span<const Eigen::Isometry3d> cameras,
                              const CameraModel& camera,
                              VisibilityStats* stats = nullptr);

// A scene's changes, ready to score from any camera poses: the actual scene's engine
// and the change evidence, built and prepared for the kernel once (a call with one
// pose costs little more than that pose in a batch). Every query is const and
// thread-safe.
class ChangeScorer {
  public:
    ChangeScorer(const SceneBundle& bundle, VisibilityOptions options = {});

    const VisibilityEngine& engine() const { return engine_; }
    const std::vector<ChangeEvidence>& evidence() const { return evidence_; }

    EvidenceCounts score(std::span<const Eigen::Isometry3d> cameras,
                         const CameraIntrinsics& intrinsics,
                         VisibilityStats* stats = nullptr) const;

  private:
    VisibilityEngine engine_;
    std::vector<ChangeEvidence> evidence_;
    struct PreparedEvidence;  // evidence_'s targets, laid out for the kernel once
    std::shared_ptr<const PreparedEvidence> prepared_;
};

}  // namespace deltaseek
