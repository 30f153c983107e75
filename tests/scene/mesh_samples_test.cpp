#include "deltaseek/mesh_samples.h"

#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

namespace deltaseek {
namespace {

TEST(MeshSamples, AreaWeightedAndDeterministic) {
    // Two triangles in z = 0: areas 1 and 3 (m2), normals +z.
    TriangleMesh m;
    m.vertices = {{0, 0, 0}, {2, 0, 0}, {0, 1, 0}, {0, 0, 0}, {3, 0, 0}, {0, -2, 0}};
    m.triangles = {{0, 1, 2}, {3, 5, 4}};
    MeshSampleOptions options;
    options.per_square_metre = 10.0;
    const SurfaceSamples s = sample_mesh_surface(m, options);
    ASSERT_EQ(s.size(), 40);  // 4 m2 x 10 by hand
    int first = 0;
    ASSERT_EQ(s.normals.size(), 40u);
    ASSERT_EQ(s.triangle.size(), 40u);
    EXPECT_EQ(s.excluded_geometry, -1);
    for (int i = 0; i < s.size(); ++i) {
        first += s.triangle[i] == 0;
        EXPECT_NEAR(s.normals[i].z(), 1.0, 1e-12);
        EXPECT_NEAR(s.points[i].z(), 0.0, 1e-12);
    }
    EXPECT_EQ(first, 10);
    // Inside their triangles.
    for (int i = 0; i < s.size(); ++i) {
        const Eigen::Vector3d p = s.points[i];
        if (s.triangle[i] == 0) {
            EXPECT_GE(p.x(), 0.0);
            EXPECT_GE(p.y(), 0.0);
            EXPECT_LE(p.x() / 2 + p.y(), 1.0 + 1e-12);
        } else {
            EXPECT_GE(p.x(), 0.0);
            EXPECT_LE(p.y(), 0.0);
            EXPECT_LE(p.x() / 3 - p.y() / 2, 1.0 + 1e-12);
        }
    }
    const SurfaceSamples again = sample_mesh_surface(m, options);
    EXPECT_EQ(again.points, s.points);
}

TEST(MeshSamples, MinimumAndEmpty) {
    TriangleMesh tiny;
    tiny.vertices = {{0, 0, 0}, {0.01, 0, 0}, {0, 0.01, 0}};
    tiny.triangles = {{0, 1, 2}};
    EXPECT_EQ(sample_mesh_surface(tiny).size(), 1);
    EXPECT_EQ(sample_mesh_surface(TriangleMesh{}).size(), 0);
}

// A triangle 1e6 m on a side would get 8e12 samples: refused before allocating them.
TEST(MeshSamples, RefusesMoreThanTheSampleLimit) {
    TriangleMesh huge;
    huge.vertices = {{0, 0, 0}, {1e6, 0, 0}, {0, 1e6, 0}};
    huge.triangles = {{0, 1, 2}};
    try {
        sample_mesh_surface(huge);
        FAIL() << "sampled a 5e11 m^2 triangle";
    } catch (const std::length_error& error) {
        EXPECT_STREQ(
            error.what(),
            "the mesh would get 8e+12 samples (limit 1e+06): its area is 5e+11 m^2");
    }
    // 250 m x 250 m at 16 a square metre stays within it.
    huge.vertices = {{0, 0, 0}, {250, 0, 0}, {0, 250, 0}};
    EXPECT_EQ(sample_mesh_surface(huge).size(), 500000);
}

}  // namespace
}  // namespace deltaseek
