#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Geometry>

#include "cpu/segment_batch.h"
#include "deltaseek/kernels/types.h"

namespace deltaseek::kernels::cpu {

// A ray tracer sees a box as its 12 surface triangles, so a segment lying wholly inside
// a box crosses none of them; docs/model.md §5.4 counts it blocked (the segment
// intersects the box, as the slab test of kernels/reference/ says). Only a segment that
// starts inside a box can be wholly inside it, so this matters only for a camera inside
// (or within the clearance of) a box: rare, and one bounds test per box otherwise.
// Meshes are surfaces in every backend.
class SolidBoxes {
  public:
    SolidBoxes() = default;
    explicit SolidBoxes(const std::vector<OrientedBox>& boxes);  // throws std::bad_alloc

    // For each segment not yet occluded: occluded[i] = 1 when its trimmed segment meets
    // a box (other than excluded[i]) that contains the batch origin, by the exact slab
    // test. Box ids are indices into the constructor's vector.
    void mark_interior_segments(const SegmentBatch& batch, double clearance,
                                std::uint8_t* occluded) const noexcept;

  private:
    std::vector<OrientedBox> boxes_;
    std::vector<Eigen::AlignedBox3d> bounds_;  // world-frame bounds of each box
};

}  // namespace deltaseek::kernels::cpu
