#include "reference/segment_occluders.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>
#include "deltaseek/kernels/assert.h"

namespace deltaseek::kernels::reference {
namespace {

std::array<Eigen::Vector3d, 8> box_corners(const OrientedBox& box) {
    std::array<Eigen::Vector3d, 8> corners;
    for (int c = 0; c < 8; ++c) {
        const Eigen::Vector3d local((c & 1) ? 1.0 : -1.0, (c & 2) ? 1.0 : -1.0,
                                    (c & 4) ? 1.0 : -1.0);
        corners[c] = box.center + box.rotation * local.cwiseProduct(box.half_extents);
    }
    return corners;
}

double clamp01(double v) { return std::clamp(v, 0.0, 1.0); }

}  // namespace

SegmentOccluders::SegmentOccluders(const OccluderScene& scene) : boxes_(scene.boxes) {
    auto id = static_cast<std::int32_t>(scene.boxes.size());
    for (const TriangleMesh& mesh : scene.meshes) {
        for (const auto& t : mesh.triangles) {
            DS_ASSERT(t[0] < mesh.vertices.size() && t[1] < mesh.vertices.size() &&
                          t[2] < mesh.vertices.size(),
                      "OcclusionKernel::create checked every triangle index");
            triangles_.push_back({mesh.vertices[t[0]].cast<double>(),
                                  mesh.vertices[t[1]].cast<double>(),
                                  mesh.vertices[t[2]].cast<double>(), id});
        }
        ++id;
    }
    geometry_count_ = id;
}

bool trim_segment(const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                  double clearance, Eigen::Vector3d* a, Eigen::Vector3d* b) noexcept {
    const Eigen::Vector3d delta = to - from;
    const double length = delta.norm();
    if (!(length - clearance >= clearance)) return false;
    const Eigen::Vector3d direction = delta / length;
    *a = from + clearance * direction;
    *b = from + (length - clearance) * direction;
    return true;
}

bool SegmentOccluders::is_occluded(const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                                   std::int32_t excluded_geometry,
                                   double clearance) const noexcept {
    DS_ASSERT(excluded_geometry >= -1 && excluded_geometry < geometry_count_,
              "excluded_geometry is -1 or a geometry id (checked by prepare)");
    Eigen::Vector3d a, b;
    if (!trim_segment(from, to, clearance, &a, &b)) return false;
    for (std::size_t i = 0; i < boxes_.size(); ++i) {
        if (static_cast<std::int32_t>(i) == excluded_geometry) continue;
        if (segment_hits_box(boxes_[i], a, b)) return true;
    }
    for (const Triangle& t : triangles_) {
        if (t.geometry == excluded_geometry) continue;
        if (segment_hits_triangle(t.v0, t.v1, t.v2, a, b)) return true;
    }
    return false;
}

double SegmentOccluders::boundary_distance(const Eigen::Vector3d& from,
                                           const Eigen::Vector3d& to,
                                           std::int32_t excluded_geometry,
                                           double clearance) const noexcept {
    double best = std::numeric_limits<double>::infinity();
    Eigen::Vector3d a, b;
    if (!trim_segment(from, to, clearance, &a, &b)) return best;
    for (std::size_t i = 0; i < boxes_.size(); ++i) {
        if (static_cast<std::int32_t>(i) == excluded_geometry) continue;
        const auto corners = box_corners(boxes_[i]);
        for (int c = 0; c < 8; ++c) {
            for (int bit : {1, 2, 4}) {
                if ((c & bit) != 0) continue;
                best = std::min(
                    best, segment_segment_distance(a, b, corners[c], corners[c | bit]));
            }
        }
        best = std::min({best, point_box_surface_distance(boxes_[i], a),
                         point_box_surface_distance(boxes_[i], b)});
    }
    for (const Triangle& t : triangles_) {
        if (t.geometry == excluded_geometry) continue;
        best = std::min({best, segment_segment_distance(a, b, t.v0, t.v1),
                         segment_segment_distance(a, b, t.v1, t.v2),
                         segment_segment_distance(a, b, t.v2, t.v0),
                         point_triangle_distance(a, t.v0, t.v1, t.v2),
                         point_triangle_distance(b, t.v0, t.v1, t.v2)});
    }
    return best;
}

bool segment_hits_box(const OrientedBox& box, const Eigen::Vector3d& a,
                      const Eigen::Vector3d& b) noexcept {
    // Slab test in the box's own frame, where it is [-h, h] on each axis.
    const Eigen::Vector3d pa = box.rotation.transpose() * (a - box.center);
    const Eigen::Vector3d pb = box.rotation.transpose() * (b - box.center);
    const Eigen::Vector3d d = pb - pa;
    double t0 = 0.0;
    double t1 = 1.0;
    for (int k = 0; k < 3; ++k) {
        const double h = box.half_extents[k];
        if (d[k] == 0.0) {
            if (std::abs(pa[k]) > h) return false;
            continue;
        }
        double enter = (-h - pa[k]) / d[k];
        double leave = (h - pa[k]) / d[k];
        if (enter > leave) std::swap(enter, leave);
        t0 = std::max(t0, enter);
        t1 = std::min(t1, leave);
        if (t0 > t1) return false;
    }
    return true;
}

bool segment_hits_triangle(const Eigen::Vector3d& v0, const Eigen::Vector3d& v1,
                           const Eigen::Vector3d& v2, const Eigen::Vector3d& a,
                           const Eigen::Vector3d& b) noexcept {
    // Moller-Trumbore with the segment as a + t (b - a), t in [0, 1].
    const Eigen::Vector3d d = b - a;
    const Eigen::Vector3d e1 = v1 - v0;
    const Eigen::Vector3d e2 = v2 - v0;
    const Eigen::Vector3d p = d.cross(e2);
    const double det = e1.dot(p);
    if (det == 0.0) return false;
    const double inv_det = 1.0 / det;
    const Eigen::Vector3d s = a - v0;
    const double u = s.dot(p) * inv_det;
    if (u < 0.0 || u > 1.0) return false;
    const Eigen::Vector3d q = s.cross(e1);
    const double v = d.dot(q) * inv_det;
    if (v < 0.0 || u + v > 1.0) return false;
    const double t = e2.dot(q) * inv_det;
    return t >= 0.0 && t <= 1.0;
}

double segment_segment_distance(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                                const Eigen::Vector3d& q0,
                                const Eigen::Vector3d& q1) noexcept {
    // Ericson, Real-Time Collision Detection, 5.1.9.
    const Eigen::Vector3d d1 = p1 - p0;
    const Eigen::Vector3d d2 = q1 - q0;
    const Eigen::Vector3d r = p0 - q0;
    const double a = d1.squaredNorm();
    const double e = d2.squaredNorm();
    const double f = d2.dot(r);
    double s = 0.0;
    double t = 0.0;
    if (a == 0.0 && e == 0.0) return r.norm();
    if (a == 0.0) {
        t = clamp01(f / e);
    } else {
        const double c = d1.dot(r);
        if (e == 0.0) {
            s = clamp01(-c / a);
        } else {
            const double b = d1.dot(d2);
            const double denom = a * e - b * b;
            s = denom > 0.0 ? clamp01((b * f - c * e) / denom) : 0.0;
            t = (b * s + f) / e;
            if (t < 0.0) {
                t = 0.0;
                s = clamp01(-c / a);
            } else if (t > 1.0) {
                t = 1.0;
                s = clamp01((b - c) / a);
            }
        }
    }
    return ((p0 + s * d1) - (q0 + t * d2)).norm();
}

double point_triangle_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& v0,
                               const Eigen::Vector3d& v1,
                               const Eigen::Vector3d& v2) noexcept {
    // Ericson 5.1.5: closest point by Voronoi region.
    const Eigen::Vector3d ab = v1 - v0;
    const Eigen::Vector3d ac = v2 - v0;
    const Eigen::Vector3d ap = p - v0;
    const double d1 = ab.dot(ap);
    const double d2 = ac.dot(ap);
    if (d1 <= 0.0 && d2 <= 0.0) return (p - v0).norm();
    const Eigen::Vector3d bp = p - v1;
    const double d3 = ab.dot(bp);
    const double d4 = ac.dot(bp);
    if (d3 >= 0.0 && d4 <= d3) return (p - v1).norm();
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
        return (p - (v0 + (d1 / (d1 - d3)) * ab)).norm();
    }
    const Eigen::Vector3d cp = p - v2;
    const double d5 = ab.dot(cp);
    const double d6 = ac.dot(cp);
    if (d6 >= 0.0 && d5 <= d6) return (p - v2).norm();
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
        return (p - (v0 + (d2 / (d2 - d6)) * ac)).norm();
    }
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
        return (p - (v1 + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (v2 - v1))).norm();
    }
    const double sum = va + vb + vc;
    if (!(sum > 0.0)) {  // degenerate triangle: nearest of its edges
        return std::min({segment_segment_distance(p, p, v0, v1),
                         segment_segment_distance(p, p, v1, v2),
                         segment_segment_distance(p, p, v2, v0)});
    }
    const double v = vb / sum;
    const double w = vc / sum;
    return (p - (v0 + v * ab + w * ac)).norm();
}

double point_box_surface_distance(const OrientedBox& box,
                                  const Eigen::Vector3d& p) noexcept {
    const Eigen::Vector3d local = box.rotation.transpose() * (p - box.center);
    const Eigen::Vector3d q = local.cwiseAbs() - box.half_extents;
    if ((q.array() > 0.0).any()) return q.cwiseMax(0.0).norm();
    return -q.maxCoeff();
}

}  // namespace deltaseek::kernels::reference
