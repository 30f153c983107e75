#pragma once

#include <cstdint>

#include <Eigen/Core>

namespace deltaseek::kernels::cpu {

// Segments from one origin (the camera) to many end points (the survivors of one
// camera), structure of arrays. Non-owning.
struct SegmentBatch {
    Eigen::Vector3d origin = Eigen::Vector3d::Zero();
    const double* x = nullptr;
    const double* y = nullptr;
    const double* z = nullptr;
    const std::int32_t* excluded =
        nullptr;  // per segment: geometry that never blocks, or -1
    std::int32_t count = 0;
};

}  // namespace deltaseek::kernels::cpu
