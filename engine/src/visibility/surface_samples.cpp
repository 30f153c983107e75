#include <cmath>
#include <stdexcept>

#include "deltaseek/error.h"
#include "deltaseek/mesh_samples.h"
#include "deltaseek/visibility.h"

namespace deltaseek {

bool is_admissible(double visibility, double threshold) {
    return visibility >= threshold - 1e-12;
}

OrientedBox oriented_box(const Element& element) {
    OrientedBox box;
    box.center = element.pose.xyz;
    box.rotation = rotation_from_rpy(element.pose.rpy);
    box.half_extents = 0.5 * element.box_size();
    return box;
}

SurfaceSamples box_samples(const OrientedBox& box) {
    constexpr double kGrid[3] = {-2.0 / 3.0, 0.0, 2.0 / 3.0};
    SurfaceSamples samples;
    samples.points.reserve(kSamplesPerBox);
    samples.normals.reserve(kSamplesPerBox);
    for (int axis = 0; axis < 3; ++axis) {
        const int u = (axis + 1) % 3;
        const int v = (axis + 2) % 3;
        for (const double side : {1.0, -1.0}) {
            const Eigen::Vector3d normal = side * box.rotation.col(axis);
            for (const double a : kGrid) {
                for (const double b : kGrid) {
                    Eigen::Vector3d local = Eigen::Vector3d::Zero();
                    local[axis] = side * box.half_extents[axis];
                    local[u] = a * box.half_extents[u];
                    local[v] = b * box.half_extents[v];
                    samples.points.push_back(box.center + box.rotation * local);
                    samples.normals.push_back(normal);
                }
            }
        }
    }
    return samples;
}

TriangleMesh world_mesh(const Element& element, const TriangleMesh& file) {
    const Eigen::Matrix4d& world_from_file = element.geometry.world_from_file;
    TriangleMesh mesh;
    mesh.triangles = file.triangles;
    mesh.vertices.reserve(file.vertices.size());
    for (const Eigen::Vector3d& v : file.vertices) {
        mesh.vertices.push_back(world_from_file.topLeftCorner<3, 3>() * v +
                                world_from_file.topRightCorner<3, 1>());
    }
    return mesh;
}

SurfaceSamples element_target_samples(const Element& element, int own_geometry,
                                      const TriangleMesh* file) {
    if (element.geometry.type != GeometryType::kMesh) {
        SurfaceSamples samples = box_samples(oriented_box(element));
        samples.excluded_geometry = own_geometry;
        return samples;
    }
    if (file == nullptr) {
        throw std::invalid_argument("element_target_samples: element '" + element.id +
                                    "' is a mesh and no mesh file was given");
    }
    SurfaceSamples samples;
    try {
        samples = sample_mesh_surface(world_mesh(element, *file));
    } catch (const std::length_error& error) {
        throw InputError(element.geometry.mesh_file,
                         "element '" + element.id + "': " + error.what());
    }
    if (samples.size() == 0) {  // V would be 0 / 0
        throw InputError(
            element.geometry.mesh_file,
            "element '" + element.id + "': the mesh has no triangle of any area");
    }
    // mesh_samples.h: not convex, so the mesh stays among its own occluders; the
    // kernel's end clearance (docs/model.md §5.4) keeps a sample from hiding itself.
    samples.excluded_geometry = -1;
    return samples;
}

CameraModel camera_model(const CameraIntrinsics& intrinsics) {
    CameraModel model;
    model.tan_half_hfov = intrinsics.tan_half_hfov();
    model.tan_half_vfov = intrinsics.tan_half_vfov();
    model.near = intrinsics.near;
    model.far = intrinsics.far;
    return model;
}

}  // namespace deltaseek
