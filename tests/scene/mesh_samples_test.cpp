#include "deltaseek/mesh_samples.h"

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
    const MeshSamples s = sample_mesh_surface(m, options);
    ASSERT_EQ(s.points.cols(), 40);  // 4 m2 x 10 by hand
    int first = 0;
    for (int i = 0; i < s.points.cols(); ++i) {
        first += s.triangle[i] == 0;
        EXPECT_NEAR(s.normals.col(i).z(), 1.0, 1e-12);
        EXPECT_NEAR(s.points(2, i), 0.0, 1e-12);
    }
    EXPECT_EQ(first, 10);
    // Inside their triangles.
    for (int i = 0; i < s.points.cols(); ++i) {
        const Eigen::Vector3d p = s.points.col(i);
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
    const MeshSamples again = sample_mesh_surface(m, options);
    EXPECT_EQ(again.points, s.points);
}

TEST(MeshSamples, MinimumAndEmpty) {
    TriangleMesh tiny;
    tiny.vertices = {{0, 0, 0}, {0.01, 0, 0}, {0, 0.01, 0}};
    tiny.triangles = {{0, 1, 2}};
    EXPECT_EQ(sample_mesh_surface(tiny).points.cols(), 1);
    EXPECT_EQ(sample_mesh_surface(TriangleMesh{}).points.cols(), 0);
}

}  // namespace
}  // namespace deltaseek
