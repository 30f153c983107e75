#include "reference/segment_occluders.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "kernel_test_scenes.h"

namespace deltaseek::kernels::reference {
namespace {

using kernel_testing::make_box;

// The cube [-1, 1]^3.
const OrientedBox kCube = make_box({0, 0, 0}, {2, 2, 2});

TEST(KernelSegmentOccludersTest, SlabTestByHand) {
    EXPECT_TRUE(segment_hits_box(kCube, {-2, 0, 0}, {2, 0, 0}));      // through
    EXPECT_TRUE(segment_hits_box(kCube, {-2, 0.5, 0}, {0, 0.5, 0}));  // ends inside
    EXPECT_TRUE(segment_hits_box(kCube, {-2, 0, 0}, {-1, 0, 0}));     // touches: closed
    EXPECT_FALSE(segment_hits_box(kCube, {-2, 0, 0}, {-1.001, 0, 0}));
    EXPECT_FALSE(
        segment_hits_box(kCube, {-2, 1.01, 0}, {2, 1.01, 0}));  // parallel, beside
    EXPECT_FALSE(
        segment_hits_box(kCube, {-3, 0, 0}, {0, 3, 0}));  // passes the corner region
    EXPECT_TRUE(segment_hits_box(kCube, {-3, 0, 0}, {0, 0.5, 0}));
    // Yawed 45 degrees the cube reaches sqrt(2) along x and y.
    const OrientedBox diamond = make_box({0, 0, 0}, {2, 2, 2}, std::numbers::pi / 4);
    EXPECT_TRUE(segment_hits_box(diamond, {-2, 1.3, 0}, {2, 1.3, 0}));
    EXPECT_TRUE(segment_hits_box(diamond, {1.35, -2, 0}, {1.35, 2, 0}));
    EXPECT_FALSE(segment_hits_box(diamond, {1.45, -2, 0}, {1.45, 2, 0}));
}

TEST(KernelSegmentOccludersTest, TriangleTestByHand) {
    const Eigen::Vector3d a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
    EXPECT_TRUE(segment_hits_triangle(a, b, c, {0.2, 0.2, -1}, {0.2, 0.2, 1}));
    EXPECT_FALSE(
        segment_hits_triangle(a, b, c, {0.6, 0.6, -1}, {0.6, 0.6, 1}));  // u+v > 1
    EXPECT_FALSE(
        segment_hits_triangle(a, b, c, {0.2, 0.2, 0.1}, {0.2, 0.2, 1}));  // short
    EXPECT_TRUE(
        segment_hits_triangle(a, b, c, {0.2, 0.2, 0.0}, {0.2, 0.2, 1}));  // touches
}

TEST(KernelSegmentOccludersTest, DistancesByHand) {
    // Skew segments one metre apart.
    EXPECT_DOUBLE_EQ(
        segment_segment_distance({0, 0, 0}, {1, 0, 0}, {0.5, 1, -1}, {0.5, 1, 1}), 1.0);
    // Parallel, offset along their length: end to end.
    EXPECT_DOUBLE_EQ(segment_segment_distance({0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}),
                     1.0);
    const Eigen::Vector3d a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
    EXPECT_DOUBLE_EQ(point_triangle_distance({0.2, 0.2, 0.5}, a, b, c), 0.5);
    EXPECT_DOUBLE_EQ(point_triangle_distance({-1, 0, 0}, a, b, c), 1.0);
    EXPECT_NEAR(point_triangle_distance({1, 1, 0}, a, b, c), std::sqrt(0.5), 1e-15);
    EXPECT_DOUBLE_EQ(point_box_surface_distance(kCube, {0.25, 0, 0}), 0.75);
    EXPECT_DOUBLE_EQ(point_box_surface_distance(kCube, {3, 0, 0}), 2.0);
    EXPECT_DOUBLE_EQ(point_box_surface_distance(kCube, {2, 2, 1}), std::sqrt(2.0));
}

TEST(KernelSegmentOccludersTest, OcclusionExcludesAndTrims) {
    OccluderScene scene;
    scene.boxes = {kCube};
    scene.meshes = {kernel_testing::box_mesh(make_box({5, 0, 0}, {1, 1, 1}))};
    const SegmentOccluders occluders(scene);
    EXPECT_EQ(occluders.geometry_count(), 2);
    EXPECT_TRUE(occluders.is_occluded({-3, 0, 0}, {3, 0, 0}, -1, 1e-4));
    EXPECT_FALSE(occluders.is_occluded({-3, 0, 0}, {3, 0, 0}, 0, 1e-4));
    // Ends on the cube's face: the clearance keeps the face out.
    EXPECT_FALSE(occluders.is_occluded({-3, 0, 0}, {-1, 0, 0}, -1, 1e-4));
    EXPECT_TRUE(occluders.is_occluded({-3, 0, 0}, {-1, 0, 0}, -1, 0.0));
    // The mesh (geometry 1) spans x in [4.5, 5.5].
    EXPECT_TRUE(occluders.is_occluded({3, 0, 0}, {7, 0, 0}, 0, 1e-4));
    EXPECT_FALSE(occluders.is_occluded({3, 0, 0}, {7, 0, 0}, 1, 1e-4));
    EXPECT_FALSE(occluders.is_occluded({3, 0, 0}, {3.0001, 0, 0}, -1, 1e-4));  // empty
    // A segment passing 1e-7 m above the cube's top edge grazes it.
    const double graze =
        occluders.boundary_distance({-3, 0, 1 + 1e-7}, {3, 0, 1 + 1e-7}, 1, 1e-4);
    EXPECT_NEAR(graze, 1e-7, 1e-12);
    EXPECT_GT(occluders.boundary_distance({-3, 3, 0}, {3, 3, 0}, 1, 1e-4), 1.9);
}

}  // namespace
}  // namespace deltaseek::kernels::reference
