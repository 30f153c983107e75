#include "deltaseek/kernels/occlusion_kernel.h"

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "kernel_test_scenes.h"

namespace deltaseek::kernels {
namespace {

using kernel_testing::box_mesh;
using kernel_testing::box_samples;
using kernel_testing::box_targets;
using kernel_testing::camera_pose;
using kernel_testing::make_box;

constexpr Backend kBackends[] = {Backend::kEmbree, Backend::kScalar};

std::unique_ptr<OcclusionKernel> make_kernel(const OccluderScene& scene, Backend backend,
                                             int threads = 1) {
    std::unique_ptr<OcclusionKernel> kernel;
    KernelOptions options;
    options.backend = backend;
    options.threads = threads;
    const KernelStatus status = OcclusionKernel::create(scene, options, &kernel);
    EXPECT_EQ(status, KernelStatus::kOk) << to_string(status);
    return kernel;
}

CountMatrix count(const OcclusionKernel& kernel,
                  const std::vector<TargetSamples>& targets,
                  const std::vector<Eigen::Isometry3d>& poses,
                  KernelStats* stats = nullptr) {
    CountMatrix counts;
    const KernelStatus status =
        kernel.count_visible(targets, poses, CameraModel{}, &counts, stats);
    EXPECT_EQ(status, KernelStatus::kOk) << to_string(status);
    return counts;
}

// One sample at `point` whose normal faces the camera at `camera`.
TargetSamples facing_sample(const Eigen::Vector3d& point,
                            const Eigen::Vector3d& camera = Eigen::Vector3d::Zero()) {
    TargetSamples t;
    t.points.push_back(point);
    t.normals.push_back((camera - point).normalized());
    return t;
}

const std::vector<Eigen::Isometry3d> kAtOriginLookingX = {Eigen::Isometry3d::Identity()};

// Camera at the origin looking +x, a 1 m cube centred 3 m ahead: only the -x face (at
// x = 2.5) faces the camera; its 9 samples at y, z in {-1/3, 0, 1/3} are all inside the
// frustum (|y| <= 2.5 * 0.7215, |z| <= 2.5 * 0.5411) with cos(incidence) >= 0.99.
TEST(OcclusionKernelTest, OneBoxInFrontShowsItsNearFace) {
    OccluderScene scene;
    scene.boxes.push_back(make_box({3, 0, 0}, {1, 1, 1}));
    const std::vector<TargetSamples> targets = box_targets(scene);
    for (Backend backend : kBackends) {
        KernelStats stats;
        const CountMatrix counts =
            count(*make_kernel(scene, backend), targets, kAtOriginLookingX, &stats);
        ASSERT_EQ(counts.rows(), 1);
        ASSERT_EQ(counts.cols(), 1);
        EXPECT_EQ(counts(0, 0), 9);
        EXPECT_EQ(stats.candidate_samples, 54);
        EXPECT_EQ(stats.surviving_samples, 9);
        EXPECT_EQ(stats.rays, 9);
        EXPECT_EQ(stats.rejected_targets, 0);
    }
}

// A plate at x in [1.4, 1.6] covering |y|, |z| <= 1 hides all nine; one covering
// y in [0.1, 0.9] hides the y = +1/3 column only (those rays cross it at y ~ 0.2).
TEST(OcclusionKernelTest, OccluderBetweenHidesSamples) {
    const OrientedBox target = make_box({3, 0, 0}, {1, 1, 1});
    const std::vector<TargetSamples> targets = {box_samples(target, 0)};
    for (Backend backend : kBackends) {
        OccluderScene full;
        full.boxes = {target, make_box({1.5, 0, 0}, {0.2, 2, 2})};
        EXPECT_EQ(count(*make_kernel(full, backend), targets, kAtOriginLookingX)(0, 0),
                  0);

        OccluderScene partial;
        partial.boxes = {target, make_box({1.5, 0.5, 0}, {0.2, 0.8, 2})};
        EXPECT_EQ(count(*make_kernel(partial, backend), targets, kAtOriginLookingX)(0, 0),
                  6);
    }
}

// Target samples of a cube inside a larger box G: G blocks them unless G is the
// excluded geometry (the "missing" case of §5: the vacated box among all occluders).
TEST(OcclusionKernelTest, ExcludedGeometryDoesNotBlock) {
    const OrientedBox inner = make_box({3, 0, 0}, {1, 1, 1});
    for (Backend backend : kBackends) {
        OccluderScene scene;
        scene.boxes = {make_box({3, 0, 0}, {1.2, 1.2, 1.2}), inner};
        const auto kernel = make_kernel(scene, backend);
        EXPECT_EQ(count(*kernel, {box_samples(inner, 0)}, kAtOriginLookingX)(0, 0), 9);
        EXPECT_EQ(count(*kernel, {box_samples(inner, 1)}, kAtOriginLookingX)(0, 0), 0);
        EXPECT_EQ(count(*kernel, {box_samples(inner, -1)}, kAtOriginLookingX)(0, 0), 0);

        // The same with G given as a mesh: geometry id = boxes.size() + 0 = 1.
        OccluderScene mesh_scene;
        mesh_scene.boxes = {inner};
        mesh_scene.meshes = {box_mesh(make_box({3, 0, 0}, {1.2, 1.2, 1.2}))};
        const auto mesh_kernel = make_kernel(mesh_scene, backend);
        EXPECT_EQ(count(*mesh_kernel, {box_samples(inner, 1)}, kAtOriginLookingX)(0, 0),
                  9);
        EXPECT_EQ(count(*mesh_kernel, {box_samples(inner, 0)}, kAtOriginLookingX)(0, 0),
                  0);
    }
}

// With more than 32 geometries Embree excludes by occlusion filter instead of ray masks:
// the same cases, the 1.2 m box G now geometry 35 among 39 far-away boxes.
TEST(OcclusionKernelTest, ExcludedGeometryDoesNotBlockAmongManyGeometries) {
    const OrientedBox inner = make_box({3, 0, 0}, {1, 1, 1});
    OccluderScene scene;
    for (int i = 0; i < 40; ++i)
        scene.boxes.push_back(make_box({-10.0 - 2 * i, 0, 0}, {1, 1, 1}));
    scene.boxes[35] = make_box({3, 0, 0}, {1.2, 1.2, 1.2});
    scene.boxes[36] = inner;
    for (Backend backend : kBackends) {
        const auto kernel = make_kernel(scene, backend);
        EXPECT_EQ(count(*kernel, {box_samples(inner, 35)}, kAtOriginLookingX)(0, 0), 9);
        EXPECT_EQ(count(*kernel, {box_samples(inner, 36)}, kAtOriginLookingX)(0, 0), 0);
        EXPECT_EQ(count(*kernel, {box_samples(inner, 2)}, kAtOriginLookingX)(0, 0), 0);
    }
}

// docs/model.md §3: near 0.3 and far 5.0 cut the optical-axis coordinate f, not the
// Euclidean range; the sides are |y| <= f tan(hfov/2), |z| <= f tan(vfov/2).
TEST(OcclusionKernelTest, FrustumEdgesAreAxial) {
    const CameraModel camera;
    const double th = camera.tan_half_hfov;
    const double tv = camera.tan_half_vfov;
    struct Case {
        Eigen::Vector3d point;
        int expected;
    };
    const std::vector<Case> cases = {
        {{4.9, 1.5, 0.0}, 1},  // range 5.12 m > far, but f = 4.9 <= 5: inside
        {{4.999, 0, 0}, 1},
        {{5.001, 0, 0}, 0},
        {{5.1, 0, 0}, 0},
        {{0.31, 0, 0}, 1},
        {{0.29, 0, 0}, 0},
        {{2, 0.999 * 2 * th, 0}, 1},
        {{2, -0.999 * 2 * th, 0}, 1},
        {{2, 1.001 * 2 * th, 0}, 0},
        {{2, -1.001 * 2 * th, 0}, 0},
        {{2, 0, 0.999 * 2 * tv}, 1},
        {{2, 0, -0.999 * 2 * tv}, 1},
        {{2, 0, 1.001 * 2 * tv},
         0},  // inside the horizontal half-angle, outside the vertical
        {{2, 0, -1.001 * 2 * tv}, 0},
        {{-2, 0, 0}, 0},  // behind
    };
    std::vector<TargetSamples> targets;
    for (const Case& c : cases) targets.push_back(facing_sample(c.point));
    for (Backend backend : kBackends) {
        const CountMatrix counts =
            count(*make_kernel({}, backend), targets, kAtOriginLookingX);
        for (std::size_t i = 0; i < cases.size(); ++i) {
            EXPECT_EQ(counts(static_cast<Eigen::Index>(i), 0), cases[i].expected)
                << "point " << cases[i].point.transpose();
        }
    }
}

// Camera frame: +x optical axis, +y left, +z up; R = Rz(yaw) Ry(pitch) Rx(roll).
TEST(OcclusionKernelTest, FrustumFollowsCameraRotation) {
    const std::vector<TargetSamples> targets = {
        facing_sample({0, 3, 0}),  // ahead after yaw +90 deg
        facing_sample({3, 0, 0}),
    };
    const std::vector<Eigen::Isometry3d> yawed = {
        camera_pose(Eigen::Vector3d::Zero(), std::numbers::pi / 2)};
    // Pitched down 0.17 rad (the chassis camera): elevation e is e + 0.17 above the
    // axis; tan(0.49) = 0.533 is inside tan(vfov/2) = 0.5411, tan(0.50) = 0.546 is not.
    const std::vector<TargetSamples> elevated = {
        facing_sample({3, 0, 3 * std::tan(0.32)}),
        facing_sample({3, 0, 3 * std::tan(0.33)}),
        facing_sample({3, 0, -3 * std::tan(0.17 + 0.49)}),  // below: 0.49 under the axis
        facing_sample({3, 0, -3 * std::tan(0.17 + 0.50)}),
    };
    const std::vector<Eigen::Isometry3d> pitched = {
        camera_pose(Eigen::Vector3d::Zero(), 0.0, 0.17)};
    for (Backend backend : kBackends) {
        const auto kernel = make_kernel({}, backend);
        const CountMatrix a = count(*kernel, targets, yawed);
        EXPECT_EQ(a(0, 0), 1);
        EXPECT_EQ(a(1, 0), 0);
        const CountMatrix b = count(*kernel, elevated, pitched);
        EXPECT_EQ(b(0, 0), 1);
        EXPECT_EQ(b(1, 0), 0);
        EXPECT_EQ(b(2, 0), 1);
        EXPECT_EQ(b(3, 0), 0);
    }
}

// docs/model.md §5.2: dot(n, unit(c - s)) >= cos(75 deg). The normal is tilted away
// from the direction to the camera by 74.9, 75.1 and 120 degrees.
TEST(OcclusionKernelTest, IncidenceLimitIs75Degrees) {
    const Eigen::Vector3d point(3, 0.5, 0.2);
    const Eigen::Vector3d to_camera = (-point).normalized();
    const Eigen::Vector3d axis = to_camera.cross(Eigen::Vector3d::UnitZ()).normalized();
    std::vector<TargetSamples> targets;
    for (double degrees : {0.0, 74.9, 75.1, 120.0}) {
        TargetSamples t;
        t.points = {point};
        t.normals = {Eigen::AngleAxisd(degrees * std::numbers::pi / 180, axis) *
                     to_camera};
        targets.push_back(t);
    }
    for (Backend backend : kBackends) {
        const CountMatrix counts =
            count(*make_kernel({}, backend), targets, kAtOriginLookingX);
        EXPECT_EQ(counts(0, 0), 1);
        EXPECT_EQ(counts(1, 0), 1);
        EXPECT_EQ(counts(2, 0), 0);
        EXPECT_EQ(counts(3, 0), 0);
    }
}

// The 1e-4 m clearance at both ends (§5.4): geometry reaching to within 5e-5 m of the
// sample, or of the camera, does not block; geometry reaching 2e-4 m in does.
TEST(OcclusionKernelTest, EndClearanceTrimsBothEnds) {
    const std::vector<TargetSamples> targets = {facing_sample({2, 0, 0})};
    // A slab spanning x in [lo, hi], 1 m square across the ray.
    auto slab = [](double lo, double hi) {
        OccluderScene scene;
        scene.boxes = {make_box({0.5 * (lo + hi), 0, 0}, {hi - lo, 1, 1})};
        return scene;
    };
    for (Backend backend : kBackends) {
        EXPECT_EQ(count(*make_kernel(slab(2 - 5e-5, 2.5), backend), targets,
                        kAtOriginLookingX)(0, 0),
                  1);
        EXPECT_EQ(count(*make_kernel(slab(2 - 2e-4, 2.5), backend), targets,
                        kAtOriginLookingX)(0, 0),
                  0);
        EXPECT_EQ(count(*make_kernel(slab(-0.5, 5e-5), backend), targets,
                        kAtOriginLookingX)(0, 0),
                  1);
        EXPECT_EQ(count(*make_kernel(slab(-0.5, 2e-4), backend), targets,
                        kAtOriginLookingX)(0, 0),
                  0);
    }
}

// A box given as a TriangleMesh occludes exactly as the box (float-exact coordinates).
TEST(OcclusionKernelTest, MeshOccluderMatchesBox) {
    const OrientedBox target = make_box({3, 0, 0}, {1, 1, 1});
    const OrientedBox blocker = make_box({1.5, 0.5, 0}, {0.25, 0.75, 2});
    std::vector<Eigen::Isometry3d> poses;
    for (int i = 0; i < 9; ++i)
        poses.push_back(camera_pose({0, -0.5 + 0.125 * i, 0.1}, 0.0));
    for (Backend backend : kBackends) {
        OccluderScene as_box;
        as_box.boxes = {target, blocker};
        OccluderScene as_mesh;
        as_mesh.boxes = {target};
        as_mesh.meshes = {box_mesh(blocker)};
        const std::vector<TargetSamples> targets = {box_samples(target, 0)};
        const CountMatrix box_counts =
            count(*make_kernel(as_box, backend), targets, poses);
        const CountMatrix mesh_counts =
            count(*make_kernel(as_mesh, backend), targets, poses);
        EXPECT_EQ(box_counts, mesh_counts);
        EXPECT_GT(box_counts.sum(), 0);
        EXPECT_LT(box_counts.sum(), 9 * 9);
    }
}

// Twenty random boxes, each also the target with its own geometry excluded, seen from
// random poses: counts at 1, 2 and 4 threads are identical, and so are the stats.
TEST(OcclusionKernelTest, CountsAreIdenticalAtAnyThreadCount) {
    std::mt19937 rng(7);
    const OccluderScene scene = kernel_testing::random_box_scene(rng, 20);
    const std::vector<TargetSamples> targets = box_targets(scene);
    const std::vector<Eigen::Isometry3d> poses = kernel_testing::random_poses(rng, 300);
    for (Backend backend : kBackends) {
        KernelStats one_stats;
        const CountMatrix one =
            count(*make_kernel(scene, backend, 1), targets, poses, &one_stats);
        EXPECT_GT(one.sum(), 100);
        for (int threads : {2, 4}) {
            KernelStats stats;
            EXPECT_EQ(
                count(*make_kernel(scene, backend, threads), targets, poses, &stats), one)
                << threads << " threads";
            EXPECT_EQ(stats.surviving_samples, one_stats.surviving_samples);
            EXPECT_EQ(stats.rejected_targets, one_stats.rejected_targets);
        }
    }
}

// Prepared once, scored per pose: the same counts as one batch, at any thread count,
// and a set is refused by a kernel whose geometry ids do not cover its exclusions.
TEST(OcclusionKernelTest, PreparedTargetsCountAsTheBatch) {
    std::mt19937 rng(11);
    const OccluderScene scene = kernel_testing::random_box_scene(rng, 12);
    const std::vector<TargetSamples> targets = box_targets(scene);
    const std::vector<Eigen::Isometry3d> poses = kernel_testing::random_poses(rng, 40);
    for (Backend backend : kBackends) {
        for (int threads : {1, 2}) {
            const auto kernel = make_kernel(scene, backend, threads);
            std::shared_ptr<const PreparedTargetSet> prepared;
            ASSERT_EQ(kernel->prepare(targets, &prepared), KernelStatus::kOk);
            ASSERT_EQ(prepared->size(), targets.size());
            const CountMatrix batch = count(*kernel, targets, poses);
            EXPECT_GT(batch.sum(), 20);
            CountMatrix all;
            ASSERT_EQ(kernel->count_visible(*prepared, poses, CameraModel{}, &all),
                      KernelStatus::kOk);
            EXPECT_EQ(all, batch);
            for (std::size_t p = 0; p < poses.size(); ++p) {
                CountMatrix one;
                ASSERT_EQ(kernel->count_visible(*prepared, std::span(&poses[p], 1),
                                                CameraModel{}, &one),
                          KernelStatus::kOk);
                EXPECT_EQ(one.col(0), batch.col(static_cast<Eigen::Index>(p)));
            }
        }
    }
    const auto kernel = make_kernel(scene, Backend::kEmbree);
    std::shared_ptr<const PreparedTargetSet> prepared;
    ASSERT_EQ(kernel->prepare(targets, &prepared), KernelStatus::kOk);
    OccluderScene smaller;
    smaller.boxes.push_back(scene.boxes.front());
    CountMatrix counts;
    EXPECT_EQ(make_kernel(smaller, Backend::kEmbree)
                  ->count_visible(*prepared, poses, CameraModel{}, &counts),
              KernelStatus::kInvalidArgument);
    std::vector<TargetSamples> bad = targets;
    bad[1].normals.pop_back();
    EXPECT_EQ(kernel->prepare(bad, &prepared), KernelStatus::kInvalidArgument);
    EXPECT_EQ(kernel->prepare(targets, nullptr), KernelStatus::kInvalidArgument);
}

TEST(OcclusionKernelTest, BadInputIsInvalidArgument) {
    OccluderScene scene;
    scene.boxes.push_back(make_box({3, 0, 0}, {1, 1, 1}));
    const auto kernel = make_kernel(scene, Backend::kEmbree);
    const std::vector<TargetSamples> good = {box_samples(scene.boxes[0], 0)};
    const double nan = std::numeric_limits<double>::quiet_NaN();
    CountMatrix out = CountMatrix::Constant(2, 2, 7);
    auto expect_invalid = [&](const std::vector<TargetSamples>& targets,
                              const std::vector<Eigen::Isometry3d>& poses,
                              const CameraModel& camera = {}) {
        EXPECT_EQ(kernel->count_visible(targets, poses, camera, &out),
                  KernelStatus::kInvalidArgument);
        EXPECT_EQ(out, CountMatrix::Constant(2, 2, 7));  // untouched
    };

    std::vector<TargetSamples> t = good;
    t[0].normals.pop_back();
    expect_invalid(t, kAtOriginLookingX);
    t = good;
    t[0].points[3].y() = nan;
    expect_invalid(t, kAtOriginLookingX);
    t = good;
    t[0].normals[5].x() = std::numeric_limits<double>::infinity();
    expect_invalid(t, kAtOriginLookingX);
    t = good;
    t[0].excluded_geometry = 1;  // one geometry: only 0 or -1
    expect_invalid(t, kAtOriginLookingX);
    t[0].excluded_geometry = -2;
    expect_invalid(t, kAtOriginLookingX);

    Eigen::Isometry3d bad_pose = Eigen::Isometry3d::Identity();
    bad_pose.translation().z() = nan;
    expect_invalid(good, {bad_pose});
    Eigen::Isometry3d scaled = Eigen::Isometry3d::Identity();
    scaled.linear() *= 2.0;
    expect_invalid(good, {scaled});
    CameraModel camera;
    camera.far = 0.1;  // below near
    expect_invalid(good, kAtOriginLookingX, camera);
    camera = CameraModel{};
    camera.tan_half_vfov = nan;
    expect_invalid(good, kAtOriginLookingX, camera);
    EXPECT_EQ(kernel->count_visible(good, kAtOriginLookingX, CameraModel{}, nullptr),
              KernelStatus::kInvalidArgument);

    std::unique_ptr<OcclusionKernel> made;
    KernelOptions options;
    options.threads = 0;
    EXPECT_EQ(OcclusionKernel::create(scene, options, &made),
              KernelStatus::kInvalidArgument);
    options = KernelOptions{};
    options.end_clearance = -1e-4;
    EXPECT_EQ(OcclusionKernel::create(scene, options, &made),
              KernelStatus::kInvalidArgument);
    EXPECT_EQ(OcclusionKernel::create(scene, {}, nullptr),
              KernelStatus::kInvalidArgument);
    OccluderScene bad = scene;
    bad.boxes[0].center.x() = nan;
    EXPECT_EQ(OcclusionKernel::create(bad, {}, &made), KernelStatus::kInvalidArgument);
    bad = scene;
    bad.boxes[0].half_extents.y() = -0.5;
    EXPECT_EQ(OcclusionKernel::create(bad, {}, &made), KernelStatus::kInvalidArgument);
    bad = scene;
    bad.meshes = {box_mesh(scene.boxes[0])};
    bad.meshes[0].triangles[4][1] = 8;  // 8 vertices
    EXPECT_EQ(OcclusionKernel::create(bad, {}, &made), KernelStatus::kInvalidArgument);
    EXPECT_EQ(made, nullptr);
}

TEST(OcclusionKernelTest, EmptyInputsGiveEmptyMatrices) {
    for (Backend backend : kBackends) {
        const auto kernel = make_kernel({}, backend);
        CountMatrix counts;
        ASSERT_EQ(kernel->count_visible({}, kAtOriginLookingX, CameraModel{}, &counts),
                  KernelStatus::kOk);
        EXPECT_EQ(counts.rows(), 0);
        EXPECT_EQ(counts.cols(), 1);
        const std::vector<TargetSamples> targets = {TargetSamples{}};
        ASSERT_EQ(kernel->count_visible(targets, {}, CameraModel{}, &counts),
                  KernelStatus::kOk);
        EXPECT_EQ(counts.rows(), 1);
        EXPECT_EQ(counts.cols(), 0);
    }
}

}  // namespace
}  // namespace deltaseek::kernels
