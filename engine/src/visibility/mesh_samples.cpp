#include "deltaseek/mesh_samples.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <vector>

#include <Eigen/Geometry>

namespace deltaseek {

SurfaceSamples sample_mesh_surface(const TriangleMesh& mesh,
                                   const MeshSampleOptions& options) {
    const std::size_t n_tri = mesh.triangles.size();
    std::vector<double> area(n_tri);
    double total_area = 0.0;
    for (std::size_t i = 0; i < n_tri; ++i) {
        const Eigen::Vector3i& t = mesh.triangles[i];
        area[i] = 0.5 * (mesh.vertices[t[1]] - mesh.vertices[t[0]])
                            .cross(mesh.vertices[t[2]] - mesh.vertices[t[0]])
                            .norm();
        total_area += area[i];
    }
    SurfaceSamples samples;
    if (!(total_area > 0.0)) return samples;
    const double estimate = total_area * options.per_square_metre;
    if (!(estimate <= kMaxMeshSamples)) {  // before lround, which a huge area overflows
        char text[160];
        std::snprintf(
            text, sizeof text,
            "the mesh would get %.3g samples (limit %.3g): its area is %.3g m^2",
            estimate, kMaxMeshSamples, total_area);
        throw std::length_error(text);
    }
    const long total = std::max<long>(options.min_samples, std::lround(estimate));
    samples.points.resize(total);
    samples.normals.resize(total);
    samples.triangle.resize(total);
    // Cumulative rounding: triangle i gets round(C_i) - round(C_{i-1}) samples, C the
    // running area share, so the counts add up to `total` exactly.
    // R2 sequence (Roberts 2018): alpha = (1/g, 1/g^2), g the plastic number.
    constexpr double kG = 1.32471795724474602596;
    constexpr double kA1 = 1.0 / kG, kA2 = 1.0 / (kG * kG);
    double cumulative = 0.0;
    long previous = 0, column = 0;
    for (std::size_t i = 0; i < n_tri && column < total; ++i) {
        cumulative += area[i];
        const long upto =
            std::lround(cumulative / total_area * static_cast<double>(total));
        const long count = upto - previous;
        previous = upto;
        if (count <= 0 || !(area[i] > 0.0)) continue;
        const Eigen::Vector3i& t = mesh.triangles[i];
        const Eigen::Vector3d& a = mesh.vertices[t[0]];
        const Eigen::Vector3d e1 = mesh.vertices[t[1]] - a;
        const Eigen::Vector3d e2 = mesh.vertices[t[2]] - a;
        const Eigen::Vector3d normal = e1.cross(e2).normalized();
        for (long j = 0; j < count && column < total; ++j, ++column) {
            double u = std::fmod(0.5 + static_cast<double>(j) * kA1, 1.0);
            double v = std::fmod(0.5 + static_cast<double>(j) * kA2, 1.0);
            if (u + v > 1.0) {  // fold the square onto the triangle
                u = 1.0 - u;
                v = 1.0 - v;
            }
            samples.points[column] = a + u * e1 + v * e2;
            samples.normals[column] = normal;
            samples.triangle[column] = static_cast<int>(i);
        }
    }
    samples.points.resize(column);
    samples.normals.resize(column);
    samples.triangle.resize(column);
    return samples;
}

}  // namespace deltaseek
