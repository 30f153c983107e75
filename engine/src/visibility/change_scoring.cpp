#include <algorithm>
#include <span>
#include <unordered_map>

#include "deltaseek/change_scoring.h"
#include "deltaseek/error.h"
#include "visibility/kernel_types.h"

namespace deltaseek {
namespace {

// The vacated (or removed) nominal element, box or mesh: nothing of it stands in the
// actual scene, so every actual element may block it (excluded geometry -1). A mesh's
// file is the one the actual engine has read (a displaced element keeps its file).
SurfaceSamples vacated_samples(const Scene& nominal, const std::string& id,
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
    if (actual.element_count() != static_cast<int>(bundle.actual.elements.size())) {
        throw ArgumentError("actual", "an engine of " +
                                          std::to_string(actual.element_count()) +
                                          " elements, but bundle.actual has " +
                                          std::to_string(bundle.actual.elements.size()) +
                                          ": build it over bundle.actual");
    }
    std::vector<ChangeEvidence> evidence;
    for (const Change& change : bundle.scenario.changes) {
        ChangeEvidence e;
        e.change_id = change.id;
        if (change.type != ChangeType::kMissing) {
            const auto found = actual_index.find(change.target);
            if (found == actual_index.end()) {
                throw ArgumentError("bundle", "change '" + change.id + "': element '" +
                                                  change.target +
                                                  "' is not in bundle.actual");
            }
            e.targets.push_back(actual.element_samples(found->second));
        }
        if (change.type == ChangeType::kMissing ||
            change.type == ChangeType::kDisplaced) {
            e.targets.push_back(vacated_samples(bundle.nominal, change.target, actual));
        }
        evidence.push_back(std::move(e));
    }
    return evidence;
}

bool is_admissible_count(int visible, int total) {
    // V >= 0.05 is visible / total >= 1 / 20; 64-bit so no count can overflow.
    return total > 0 && 20 * static_cast<long long>(visible) >= total;
}

namespace {

void check_cell(const EvidenceCounts& counts, std::int64_t change, std::int64_t pose) {
    check_index("change", change, counts.visible.rows());
    check_index("pose", pose, counts.visible.cols());
}

double ratio(int visible, int total) {
    return total == 0 ? 0.0 : static_cast<double>(visible) / total;
}

}  // namespace

double EvidenceCounts::visibility(std::int64_t change, std::int64_t pose) const {
    check_cell(*this, change, pose);
    return ratio(visible(change, pose), total(change, pose));
}

bool EvidenceCounts::admissible(std::int64_t change, std::int64_t pose) const {
    check_cell(*this, change, pose);
    return is_admissible_count(visible(change, pose), total(change, pose));
}

Eigen::MatrixXd EvidenceCounts::visibility() const {
    Eigen::MatrixXd v(visible.rows(), visible.cols());
    for (Eigen::Index p = 0; p < visible.cols(); ++p) {
        for (Eigen::Index c = 0; c < visible.rows(); ++c)
            v(c, p) = ratio(visible(c, p), total(c, p));
    }
    return v;
}

namespace {

// Every target of every change, in evidence order, in the kernels' layout: the rows of
// one kernel call.
std::vector<kernels::TargetSamples> all_targets(
    const std::vector<ChangeEvidence>& evidence) {
    std::vector<kernels::TargetSamples> targets;
    for (const ChangeEvidence& e : evidence) append_kernel_samples(e.targets, targets);
    return targets;
}

// Per change and pose, the target with the largest V among its rows of `counts`.
EvidenceCounts best_target_counts(const std::vector<ChangeEvidence>& evidence,
                                  const CountMatrix& counts) {
    const auto changes = static_cast<Eigen::Index>(evidence.size());
    const auto poses = counts.cols();
    EvidenceCounts result{Eigen::MatrixXi::Zero(changes, poses),
                          Eigen::MatrixXi::Zero(changes, poses)};
    int row = 0;
    for (int c = 0; c < changes; ++c) {
        for (const SurfaceSamples& target : evidence[c].targets) {
            const int total = target.size();
            for (int p = 0; p < poses; ++p) {
                const int visible = static_cast<int>(counts(row, p));
                // visible / total > best_visible / best_total, exactly; the first
                // target keeps a tie.
                const long long lhs =
                    static_cast<long long>(visible) * result.total(c, p);
                const long long rhs =
                    static_cast<long long>(result.visible(c, p)) * total;
                if (result.total(c, p) == 0 || lhs > rhs) {
                    result.visible(c, p) = visible;
                    result.total(c, p) = total;
                }
            }
            ++row;
        }
    }
    return result;
}

}  // namespace

EvidenceCounts score_evidence(const std::vector<ChangeEvidence>& evidence,
                              const VisibilityEngine& actual,
                              std::span<const Eigen::Isometry3d> cameras,
                              const CameraModel& camera, VisibilityStats* stats) {
    return best_target_counts(
        evidence, VisibilityKernelAccess::visible_samples(actual, all_targets(evidence),
                                                          cameras, camera, stats));
}

struct ChangeScorer::PreparedEvidence {
    std::shared_ptr<const kernels::PreparedTargetSet> targets;
};

ChangeScorer::ChangeScorer(const SceneBundle& bundle, VisibilityOptions options)
    : engine_(bundle.actual, options),
      evidence_(change_evidence(bundle, engine_)),
      prepared_(std::make_shared<const PreparedEvidence>(PreparedEvidence{
          VisibilityKernelAccess::prepare(engine_, all_targets(evidence_))})) {}

EvidenceCounts ChangeScorer::score(std::span<const Eigen::Isometry3d> cameras,
                                   const CameraIntrinsics& intrinsics,
                                   VisibilityStats* stats) const {
    return best_target_counts(evidence_, VisibilityKernelAccess::visible_samples(
                                             engine_, *prepared_->targets, cameras,
                                             camera_model(intrinsics), stats));
}

}  // namespace deltaseek
