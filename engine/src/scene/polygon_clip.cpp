#include "scene/polygon_clip.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>
#include <vector>

namespace deltaseek {
namespace {

constexpr double kPlaneTolerance = 1e-9;

struct Segment2 {
    Eigen::Vector2d a, b;
};

// Even-odd fill of the segments' region, split at every endpoint's u into slabs;
// in each slab the crossing segments, sorted by v, bound trapezoids pairwise.
void cap_region(const std::vector<Segment2>& segments, int axis, double value,
                double sign, TriangleMesh& out) {
    if (segments.empty()) return;
    std::vector<double> us;
    us.reserve(segments.size() * 2);
    for (const Segment2& s : segments) {
        us.push_back(s.a.x());
        us.push_back(s.b.x());
    }
    std::sort(us.begin(), us.end());
    us.erase(std::unique(us.begin(), us.end(),
                         [](double x, double y) { return std::abs(x - y) < 1e-12; }),
             us.end());
    const int u_axis = (axis + 1) % 3, v_axis = (axis + 2) % 3;
    const auto to_3d = [&](double u, double v) {
        Eigen::Vector3d p;
        p[axis] = value;
        p[u_axis] = u;
        p[v_axis] = v;
        return p;
    };
    struct Crossing {
        double v_lo, v_mid, v_hi;
    };
    std::vector<Crossing> crossings;
    for (std::size_t k = 0; k + 1 < us.size(); ++k) {
        const double u0 = us[k], u1 = us[k + 1];
        if (u1 - u0 < 1e-9) continue;
        const double um = 0.5 * (u0 + u1);
        crossings.clear();
        for (const Segment2& s : segments) {
            const double sa = s.a.x(), sb = s.b.x();
            if (std::min(sa, sb) > um || std::max(sa, sb) < um) continue;
            const auto v_at = [&](double u) {
                return s.a.y() + (s.b.y() - s.a.y()) * (u - sa) / (sb - sa);
            };
            crossings.push_back({v_at(u0), v_at(um), v_at(u1)});
        }
        std::sort(crossings.begin(), crossings.end(),
                  [](const Crossing& x, const Crossing& y) { return x.v_mid < y.v_mid; });
        for (std::size_t i = 0; i + 1 < crossings.size(); i += 2) {
            const Crossing& lo = crossings[i];
            const Crossing& hi = crossings[i + 1];
            if (hi.v_mid - lo.v_mid < 1e-12) continue;
            const int base = static_cast<int>(out.vertices.size());
            out.vertices.push_back(to_3d(u0, lo.v_lo));
            out.vertices.push_back(to_3d(u1, lo.v_hi));
            out.vertices.push_back(to_3d(u1, hi.v_hi));
            out.vertices.push_back(to_3d(u0, hi.v_lo));
            // (u, v, axis) is right-handed, so u x v points along +axis: counter-
            // clockwise in (u, v) faces +axis; the cap must face out, along sign.
            const bool flip = sign < 0.0;
            const auto add = [&](int a, int b, int c) {
                const Eigen::Vector3d& pa = out.vertices[base + a];
                const Eigen::Vector3d& pb = out.vertices[base + b];
                const Eigen::Vector3d& pc = out.vertices[base + c];
                if ((pb - pa).cross(pc - pa).norm() < 1e-18) return;
                if (flip)
                    out.triangles.emplace_back(base + a, base + c, base + b);
                else
                    out.triangles.emplace_back(base + a, base + b, base + c);
            };
            add(0, 1, 2);
            add(0, 2, 3);
        }
    }
}

}  // namespace

TriangleMesh clip_mesh_by_plane(const TriangleMesh& mesh, int axis, double value,
                                double sign) {
    TriangleMesh out;
    const auto distance = [&](const Eigen::Vector3d& p) {
        return sign * (p[axis] - value);
    };
    std::vector<double> d(mesh.vertices.size());
    std::vector<int> kept(mesh.vertices.size(), -1);
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
        d[i] = distance(mesh.vertices[i]);
    const auto keep_vertex = [&](int i) {
        if (kept[i] < 0) {
            kept[i] = static_cast<int>(out.vertices.size());
            out.vertices.push_back(mesh.vertices[i]);
        }
        return kept[i];
    };
    std::map<std::pair<int, int>, int> cut_vertex;  // shared by both triangles of an edge
    const auto cut = [&](int inside, int outside) {
        const auto key = std::minmax(inside, outside);
        if (const auto it = cut_vertex.find(key); it != cut_vertex.end())
            return it->second;
        const double t = d[inside] / (d[inside] - d[outside]);
        Eigen::Vector3d p =
            mesh.vertices[inside] + t * (mesh.vertices[outside] - mesh.vertices[inside]);
        p[axis] = value;
        const int index = static_cast<int>(out.vertices.size());
        out.vertices.push_back(p);
        cut_vertex.emplace(key, index);
        return index;
    };
    const int u_axis = (axis + 1) % 3, v_axis = (axis + 2) % 3;
    std::vector<Segment2> segments;
    for (const Eigen::Vector3i& tri : mesh.triangles) {
        bool outside[3];
        int n_out = 0;
        for (int k = 0; k < 3; ++k) {
            outside[k] = d[tri[k]] > kPlaneTolerance;
            n_out += outside[k];
        }
        if (n_out == 3) continue;
        if (n_out == 0) {
            out.triangles.emplace_back(keep_vertex(tri[0]), keep_vertex(tri[1]),
                                       keep_vertex(tri[2]));
            continue;
        }
        // Sutherland-Hodgman on the triangle: at most 4 vertices, 2 of them cut.
        int polygon[4];
        int n = 0;
        int cuts[2];
        int n_cuts = 0;
        for (int k = 0; k < 3; ++k) {
            const int a = tri[k], b = tri[(k + 1) % 3];
            const bool a_out = outside[k], b_out = outside[(k + 1) % 3];
            if (!a_out) polygon[n++] = keep_vertex(a);
            if (a_out != b_out) {
                const int c = a_out ? cut(b, a) : cut(a, b);
                polygon[n++] = c;
                cuts[n_cuts++] = c;
            }
        }
        for (int k = 1; k + 1 < n; ++k) {
            const Eigen::Vector3d& p0 = out.vertices[polygon[0]];
            if ((out.vertices[polygon[k]] - p0)
                    .cross(out.vertices[polygon[k + 1]] - p0)
                    .norm() < 1e-18) {
                continue;
            }
            out.triangles.emplace_back(polygon[0], polygon[k], polygon[k + 1]);
        }
        if (n_cuts == 2) {
            const Eigen::Vector3d& a = out.vertices[cuts[0]];
            const Eigen::Vector3d& b = out.vertices[cuts[1]];
            if ((a - b).squaredNorm() > 1e-24) {
                segments.push_back({{a[u_axis], a[v_axis]}, {b[u_axis], b[v_axis]}});
            }
        }
    }
    cap_region(segments, axis, value, sign, out);
    return out;
}

TriangleMesh clip_mesh_to_box(const TriangleMesh& mesh, const Eigen::AlignedBox3d& box) {
    TriangleMesh out = mesh;
    for (int axis = 0; axis < 3 && !out.empty(); ++axis) {
        out = clip_mesh_by_plane(out, axis, box.max()[axis], +1.0);
        if (!out.empty()) out = clip_mesh_by_plane(out, axis, box.min()[axis], -1.0);
    }
    if (out.empty()) out.vertices.clear();
    return out;
}

}  // namespace deltaseek
