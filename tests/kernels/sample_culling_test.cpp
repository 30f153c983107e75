#include "cpu/sample_culling.h"

#include <algorithm>
#include <numbers>
#include <random>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>

#include "kernel_test_scenes.h"

namespace deltaseek::kernels::cpu {
namespace {

using Point = std::tuple<double, double, double, std::int32_t>;

// The survivors as sorted (x, y, z, target) tuples.
std::vector<Point> survivor_points(const Survivors& s) {
    std::vector<Point> points;
    for (std::int32_t i = 0; i < s.count; ++i) {
        points.emplace_back(s.x[i], s.y[i], s.z[i], s.target[i]);
    }
    std::sort(points.begin(), points.end());
    return points;
}

// sample_passes on every sample, no rejection tests: what cull_camera must equal.
std::vector<Point> brute_force(const std::vector<TargetSamples>& targets,
                               const CameraFrustum& frustum) {
    std::vector<Point> points;
    for (std::size_t t = 0; t < targets.size(); ++t) {
        for (std::size_t i = 0; i < targets[t].points.size(); ++i) {
            const Eigen::Vector3d& p = targets[t].points[i];
            const Eigen::Vector3d& n = targets[t].normals[i];
            if (sample_passes(frustum, p.x(), p.y(), p.z(), n.x(), n.y(), n.z())) {
                points.emplace_back(p.x(), p.y(), p.z(), static_cast<std::int32_t>(t));
            }
        }
    }
    std::sort(points.begin(), points.end());
    return points;
}

TEST(KernelSampleCullingTest, BoxFacesBecomeSixGroupsOfNine) {
    const OrientedBox box = kernel_testing::make_box({1, 2, 3}, {1, 2, 3}, 0.4);
    const std::vector<TargetSamples> targets = {kernel_testing::box_samples(box, 5)};
    const PreparedTargets prepared = prepare_targets(targets);
    ASSERT_EQ(prepared.targets.size(), 1u);
    EXPECT_EQ(prepared.total_samples, 54);
    EXPECT_EQ(prepared.targets[0].excluded_geometry, 5);
    ASSERT_EQ(prepared.groups.size(), 6u);
    for (const SampleGroup& g : prepared.groups) {
        EXPECT_EQ(g.end - g.begin, 9);
        for (std::int32_t i = g.begin; i < g.end; ++i) {
            const Eigen::Vector3d p(prepared.x[i], prepared.y[i], prepared.z[i]);
            EXPECT_NEAR(g.normal.dot(p), g.min_offset, 1e-12);  // a face is planar
            EXPECT_LE((p - g.center).norm(), g.radius * (1 + 1e-12));
            EXPECT_LE((p - prepared.targets[0].center).norm(),
                      prepared.targets[0].radius * (1 + 1e-12));
        }
    }
}

// The whole-target and whole-group rejections never drop a sample that the per-sample
// rule keeps: box targets, scattered samples with random normals, random cameras and
// camera models (including a negative incidence limit).
TEST(KernelSampleCullingTest, RejectionTestsAreConservative) {
    std::mt19937 rng(3);
    const OccluderScene scene = kernel_testing::random_box_scene(rng, 20);
    std::vector<TargetSamples> targets = kernel_testing::box_targets(scene);
    std::uniform_real_distribution<double> coord(0.0, 10.0);
    std::normal_distribution<double> gauss;
    for (int t = 0; t < 5; ++t) {
        TargetSamples cloud;
        for (int i = 0; i < 40; ++i) {
            cloud.points.emplace_back(coord(rng), coord(rng), 0.3 * coord(rng));
            cloud.normals.push_back(
                Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng)).normalized());
        }
        targets.push_back(cloud);
    }
    const PreparedTargets prepared = prepare_targets(targets);
    Survivors survivors;
    survivors.reserve(prepared);
    const std::vector<Eigen::Isometry3d> poses = kernel_testing::random_poses(rng, 400);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::int64_t kept = 0;
    for (std::size_t p = 0; p < poses.size(); ++p) {
        CameraModel camera;
        if (p % 2 == 1) {
            camera.tan_half_hfov = 0.2 + 2 * unit(rng);
            camera.tan_half_vfov = 0.2 + 2 * unit(rng);
            camera.near = unit(rng);
            camera.far = camera.near + 8 * unit(rng);
            camera.min_cos_incidence = 2 * unit(rng) - 1;
        }
        const CameraFrustum frustum = make_frustum(poses[p], camera);
        CullCounters counters;
        cull_camera(prepared, frustum, &survivors, &counters);
        const std::vector<Point> expected = brute_force(targets, frustum);
        ASSERT_EQ(survivor_points(survivors), expected) << "pose " << p;
        EXPECT_EQ(counters.candidate_samples, prepared.total_samples);
        EXPECT_EQ(counters.surviving_samples, static_cast<std::int64_t>(expected.size()));
        for (std::int32_t i = 0; i < survivors.count; ++i) {
            EXPECT_EQ(survivors.excluded[i],
                      targets[survivors.target[i]].excluded_geometry);
        }
        kept += survivors.count;
    }
    EXPECT_GT(kept, 1000);
}

// A camera facing away from a box, and one behind every face plane of a target, reject
// the target before any per-sample test.
TEST(KernelSampleCullingTest, WholeTargetRejection) {
    const OrientedBox box = kernel_testing::make_box({3, 0, 0}, {1, 1, 1});
    const std::vector<TargetSamples> targets = {kernel_testing::box_samples(box, 0)};
    const PreparedTargets prepared = prepare_targets(targets);
    Survivors survivors;
    survivors.reserve(prepared);

    CullCounters away;
    cull_camera(prepared,
                make_frustum(kernel_testing::camera_pose({0, 0, 0}, std::numbers::pi),
                             CameraModel{}),
                &survivors, &away);
    EXPECT_EQ(away.rejected_targets, 1);
    EXPECT_EQ(survivors.count, 0);

    // Inside the box: behind every face's plane, so all six groups fail incidence.
    CullCounters inside;
    cull_camera(prepared, make_frustum(kernel_testing::camera_pose({3, 0, 0}, 0.0), {}),
                &survivors, &inside);
    EXPECT_EQ(inside.rejected_targets, 1);

    CullCounters facing;
    cull_camera(prepared, make_frustum(Eigen::Isometry3d::Identity(), {}), &survivors,
                &facing);
    EXPECT_EQ(facing.rejected_targets, 0);
    EXPECT_EQ(survivors.count, 9);
}

}  // namespace
}  // namespace deltaseek::kernels::cpu
