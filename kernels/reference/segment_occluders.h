#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "deltaseek/kernels/types.h"

// The exact scalar backend: slow, obviously right. Every box by a slab test in its own
// frame, every mesh triangle by Moller-Trumbore, double precision, no acceleration
// structure. Also the diagnostics the cross-checks use to explain a disagreement.
namespace deltaseek::kernels::reference {

class SegmentOccluders {
  public:
    // Geometry ids as in OccluderScene: boxes, then meshes. Throws std::bad_alloc only.
    explicit SegmentOccluders(const OccluderScene& scene);

    int geometry_count() const { return geometry_count_; }

    // docs/model.md §5.4: true when the segment from -> to, trimmed by `clearance` at
    // both ends, meets (touches or enters) any geometry other than excluded_geometry.
    // A segment shorter than 2 * clearance is empty and never occluded.
    bool is_occluded(const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                     std::int32_t excluded_geometry, double clearance) const noexcept;

    // The smallest distance, metres, from the trimmed segment to an edge of any geometry
    // other than excluded_geometry, or from either trimmed end to such a geometry's
    // surface: how close the segment comes to a place where a float-precision tracer may
    // decide differently. +inf when there is no other geometry.
    double boundary_distance(const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                             std::int32_t excluded_geometry,
                             double clearance) const noexcept;

  private:
    struct Triangle {
        Eigen::Vector3d v0, v1, v2;
        std::int32_t geometry;
    };
    std::vector<OrientedBox> boxes_;
    std::vector<Triangle> triangles_;
    int geometry_count_ = 0;
};

// docs/model.md §5.4: the segment from -> to without `clearance` at either end, as
// [*a, *b]; false (a, b untouched) when that is empty, i.e. shorter than 2 * clearance.
bool trim_segment(const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                  double clearance, Eigen::Vector3d* a, Eigen::Vector3d* b) noexcept;

// Closed segment [a, b] against the closed (solid) box.
bool segment_hits_box(const OrientedBox& box, const Eigen::Vector3d& a,
                      const Eigen::Vector3d& b) noexcept;

// Closed segment [a, b] against the closed triangle; a segment in the triangle's plane
// counts as a miss (it grazes, and boundary_distance says so).
bool segment_hits_triangle(const Eigen::Vector3d& v0, const Eigen::Vector3d& v1,
                           const Eigen::Vector3d& v2, const Eigen::Vector3d& a,
                           const Eigen::Vector3d& b) noexcept;

// Distance between segments [p0, p1] and [q0, q1].
double segment_segment_distance(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                                const Eigen::Vector3d& q0,
                                const Eigen::Vector3d& q1) noexcept;

// Distance from p to the closed triangle.
double point_triangle_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& v0,
                               const Eigen::Vector3d& v1,
                               const Eigen::Vector3d& v2) noexcept;

// Distance from p to the box's surface (from inside or outside).
double point_box_surface_distance(const OrientedBox& box,
                                  const Eigen::Vector3d& p) noexcept;

}  // namespace deltaseek::kernels::reference
