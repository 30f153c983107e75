#include "cpu/solid_boxes.h"

#include "deltaseek/kernels/assert.h"
#include "reference/segment_occluders.h"

namespace deltaseek::kernels::cpu {

SolidBoxes::SolidBoxes(const std::vector<OrientedBox>& boxes) : boxes_(boxes) {
    bounds_.reserve(boxes.size());
    for (const OrientedBox& box : boxes) {
        // |R| h: the half extents of the rotated box's world bounds.
        const Eigen::Vector3d reach = box.rotation.cwiseAbs() * box.half_extents;
        bounds_.emplace_back(box.center - reach, box.center + reach);
    }
}

void SolidBoxes::mark_interior_segments(const SegmentBatch& batch, double clearance,
                                        std::uint8_t* occluded) const noexcept {
    DS_ASSERT(bounds_.size() == boxes_.size(), "one world bound per box");
    DS_ASSERT(batch.count <= 0 || occluded != nullptr, "a flag per segment");
    const Eigen::Vector3d& origin = batch.origin;
    const Eigen::Vector3d pad = Eigen::Vector3d::Constant(clearance);
    for (std::size_t k = 0; k < boxes_.size(); ++k) {
        const Eigen::AlignedBox3d& b = bounds_[k];
        if ((origin.array() < (b.min() - pad).array()).any() ||
            (origin.array() > (b.max() + pad).array()).any()) {
            continue;
        }
        const OrientedBox& box = boxes_[k];
        const Eigen::Vector3d local = box.rotation.transpose() * (origin - box.center);
        if ((local.cwiseAbs().array() > (box.half_extents + pad).array()).any()) continue;
        const auto id = static_cast<std::int32_t>(k);
        for (std::int32_t i = 0; i < batch.count; ++i) {
            if (occluded[i] != 0 || batch.excluded[i] == id) continue;
            Eigen::Vector3d a, e;
            const Eigen::Vector3d end(batch.x[i], batch.y[i], batch.z[i]);
            if (reference::trim_segment(origin, end, clearance, &a, &e) &&
                reference::segment_hits_box(box, a, e)) {
                occluded[i] = 1;
            }
        }
    }
}

}  // namespace deltaseek::kernels::cpu
