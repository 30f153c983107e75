#pragma once

// Scenes, samples and poses for the kernel tests. The engine's sample generator lives
// in engine/src/visibility; this is an independent one for the kernels' own tests.

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include <Eigen/Geometry>

#include "deltaseek/kernels/types.h"

namespace deltaseek::kernels::kernel_testing {

inline OrientedBox make_box(const Eigen::Vector3d& center, const Eigen::Vector3d& size,
                            double yaw = 0.0) {
    OrientedBox box;
    box.center = center;
    box.rotation = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    box.half_extents = 0.5 * size;
    return box;
}

// docs/model.md §5.1: on each face a 3 x 3 grid at local face coordinates
// (-2/3, 0, +2/3) of the half extents, with the face's outward normal. 54 samples.
inline TargetSamples box_samples(const OrientedBox& box, int excluded_geometry) {
    constexpr std::array<double, 3> kGrid = {-2.0 / 3.0, 0.0, 2.0 / 3.0};
    TargetSamples samples;
    samples.excluded_geometry = excluded_geometry;
    for (int axis = 0; axis < 3; ++axis) {
        const int u = (axis + 1) % 3;
        const int v = (axis + 2) % 3;
        for (double side : {-1.0, 1.0}) {
            Eigen::Vector3d normal_local = Eigen::Vector3d::Zero();
            normal_local[axis] = side;
            for (double a : kGrid) {
                for (double b : kGrid) {
                    Eigen::Vector3d local = Eigen::Vector3d::Zero();
                    local[axis] = side * box.half_extents[axis];
                    local[u] = a * box.half_extents[u];
                    local[v] = b * box.half_extents[v];
                    samples.points.push_back(box.center + box.rotation * local);
                    samples.normals.push_back(box.rotation * normal_local);
                }
            }
        }
    }
    return samples;
}

// The box as 12 float triangles, triangulated independently of the Embree adapter.
inline TriangleMesh box_mesh(const OrientedBox& box) {
    TriangleMesh mesh;
    for (int c = 0; c < 8; ++c) {
        const Eigen::Vector3d s((c & 1) ? 1.0 : -1.0, (c & 2) ? 1.0 : -1.0,
                                (c & 4) ? 1.0 : -1.0);
        mesh.vertices.push_back(
            (box.center + box.rotation * s.cwiseProduct(box.half_extents)).cast<float>());
    }
    // Quads as corner cycles, split along the other diagonal than the adapter's.
    const std::array<std::array<std::uint32_t, 4>, 6> quads = {{
        {0, 4, 6, 2},
        {1, 3, 7, 5},
        {0, 1, 5, 4},
        {2, 6, 7, 3},
        {0, 2, 3, 1},
        {4, 5, 7, 6},
    }};
    for (const auto& q : quads) {
        mesh.triangles.push_back({q[0], q[1], q[3]});
        mesh.triangles.push_back({q[1], q[2], q[3]});
    }
    return mesh;
}

inline Eigen::Matrix3d random_rotation(std::mt19937& rng) {
    std::normal_distribution<double> normal;
    Eigen::Quaterniond q(normal(rng), normal(rng), normal(rng), normal(rng));
    q.normalize();
    return q.toRotationMatrix();
}

// `count` boxes with random rotation in a 10 x 10 x 3 m room.
inline OccluderScene random_box_scene(std::mt19937& rng, int count) {
    std::uniform_real_distribution<double> xy(0.0, 10.0);
    std::uniform_real_distribution<double> z(0.0, 3.0);
    std::uniform_real_distribution<double> size(0.2, 2.5);
    OccluderScene scene;
    for (int i = 0; i < count; ++i) {
        OrientedBox box;
        box.center = Eigen::Vector3d(xy(rng), xy(rng), z(rng));
        box.rotation = random_rotation(rng);
        box.half_extents = 0.5 * Eigen::Vector3d(size(rng), size(rng), size(rng));
        scene.boxes.push_back(box);
    }
    return scene;
}

// Every box of the scene as a target, its own geometry excluded (docs/model.md §5.4).
inline std::vector<TargetSamples> box_targets(const OccluderScene& scene) {
    std::vector<TargetSamples> targets;
    for (std::size_t i = 0; i < scene.boxes.size(); ++i) {
        targets.push_back(box_samples(scene.boxes[i], static_cast<int>(i)));
    }
    return targets;
}

// world_from_camera with R = Rz(yaw) * Ry(pitch) * Rx(roll) (docs/model.md §1).
inline Eigen::Isometry3d camera_pose(const Eigen::Vector3d& position, double yaw,
                                     double pitch = 0.0, double roll = 0.0) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                     Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                     Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                        .toRotationMatrix();
    pose.translation() = position;
    return pose;
}

inline std::vector<Eigen::Isometry3d> random_poses(std::mt19937& rng, int count) {
    std::uniform_real_distribution<double> xy(-1.0, 11.0);
    std::uniform_real_distribution<double> z(0.2, 2.8);
    std::uniform_real_distribution<double> yaw(-std::numbers::pi, std::numbers::pi);
    std::uniform_real_distribution<double> pitch(-0.6, 0.6);
    std::uniform_real_distribution<double> roll(-std::numbers::pi, std::numbers::pi);
    std::vector<Eigen::Isometry3d> poses;
    for (int i = 0; i < count; ++i) {
        poses.push_back(camera_pose(Eigen::Vector3d(xy(rng), xy(rng), z(rng)), yaw(rng),
                                    pitch(rng), roll(rng)));
    }
    return poses;
}

// Poses 1 to 5 m from a random box of the scene, looking at it (with up to ~0.3 rad of
// aim noise) at a random roll: more survivors per pose than random_poses.
inline std::vector<Eigen::Isometry3d> aimed_poses(std::mt19937& rng, int count,
                                                  const OccluderScene& scene) {
    std::uniform_int_distribution<std::size_t> pick(0, scene.boxes.size() - 1);
    std::uniform_real_distribution<double> distance(1.0, 5.0);
    std::uniform_real_distribution<double> noise(-0.3, 0.3);
    std::uniform_real_distribution<double> roll(-std::numbers::pi, std::numbers::pi);
    std::normal_distribution<double> normal;
    std::vector<Eigen::Isometry3d> poses;
    for (int i = 0; i < count; ++i) {
        const Eigen::Vector3d target = scene.boxes[pick(rng)].center;
        Eigen::Vector3d offset(normal(rng), normal(rng), 0.3 * normal(rng));
        Eigen::Vector3d position = target + distance(rng) * offset.normalized();
        position.z() = std::clamp(position.z(), 0.2, 2.8);
        const Eigen::Vector3d look = target - position;
        const double yaw = std::atan2(look.y(), look.x()) + noise(rng);
        const double pitch = -std::atan2(look.z(), look.head<2>().norm()) + noise(rng);
        poses.push_back(camera_pose(position, yaw, pitch, roll(rng)));
    }
    return poses;
}

// True when p is within `margin` of the inside of any box of the scene.
inline bool is_inside_any_box(const OccluderScene& scene, const Eigen::Vector3d& p,
                              double margin) {
    for (const OrientedBox& box : scene.boxes) {
        const Eigen::Vector3d local = box.rotation.transpose() * (p - box.center);
        if ((local.cwiseAbs() - box.half_extents).maxCoeff() <= margin) return true;
    }
    return false;
}

}  // namespace deltaseek::kernels::kernel_testing
