#include "scene/polygon_clip.h"

#include <random>

#include <gtest/gtest.h>

namespace deltaseek {
namespace {

// A closed box [lo, hi] with outward counter-clockwise triangles.
TriangleMesh box_mesh(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
    TriangleMesh m;
    for (int i = 0; i < 8; ++i) {
        m.vertices.emplace_back((i & 1) ? hi.x() : lo.x(), (i & 2) ? hi.y() : lo.y(),
                                (i & 4) ? hi.z() : lo.z());
    }
    m.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                   {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
    return m;
}

TriangleMesh merge(const TriangleMesh& a, const TriangleMesh& b) {
    TriangleMesh m = a;
    const int base = static_cast<int>(m.vertices.size());
    m.vertices.insert(m.vertices.end(), b.vertices.begin(), b.vertices.end());
    for (const Eigen::Vector3i& t : b.triangles)
        m.triangles.push_back(t + Eigen::Vector3i::Constant(base));
    return m;
}

// Signed volume by the divergence theorem: only right for a closed, outward mesh.
double volume(const TriangleMesh& m) {
    double v = 0.0;
    for (const Eigen::Vector3i& t : m.triangles) {
        v += m.vertices[t[0]].dot(m.vertices[t[1]].cross(m.vertices[t[2]])) / 6.0;
    }
    return v;
}

TEST(MeshClip, BoxCutIsClosed) {
    const TriangleMesh box = box_mesh({0, 0, 0}, {4, 0.2, 2.5});
    EXPECT_NEAR(volume(box), 2.0, 1e-12);
    const TriangleMesh cut = clip_mesh_to_box(
        box, Eigen::AlignedBox3d(Eigen::Vector3d(1, -1, -1), Eigen::Vector3d(3, 1, 2)));
    // By hand: [1, 3] x [0, 0.2] x [0, 2] = 0.8 m3, area 2 (2*0.2 + 2*2 + 0.2*2) = 9.6.
    EXPECT_NEAR(volume(cut), 0.8, 1e-12);
    EXPECT_NEAR(cut.area(), 9.6, 1e-12);
}

// Two shells side by side: each cut is capped on its own (even-odd).
TEST(MeshClip, TwoShellsAreCappedSeparately) {
    TriangleMesh ring = box_mesh({0, 0, 0}, {1, 0.2, 3});             // left jamb
    ring = merge(ring, box_mesh({2, 0, 0}, {3, 0.2, 3}));             // right jamb
    const TriangleMesh cut = clip_mesh_by_plane(ring, 2, 1.0, +1.0);  // keep z <= 1
    EXPECT_NEAR(volume(cut), 2 * 0.2, 1e-12);
    EXPECT_NEAR(cut.area(), 2 * (2 * 0.2 + 2 * 1 + 2 * 0.2), 1e-12);
}

TEST(MeshClip, OutsideAndInside) {
    const TriangleMesh box = box_mesh({0, 0, 0}, {1, 1, 1});
    EXPECT_TRUE(clip_mesh_to_box(box, Eigen::AlignedBox3d(Eigen::Vector3d(5, 5, 5),
                                                          Eigen::Vector3d(6, 6, 6)))
                    .empty());
    const TriangleMesh same = clip_mesh_to_box(
        box, Eigen::AlignedBox3d(Eigen::Vector3d(-1, -1, -1), Eigen::Vector3d(2, 2, 2)));
    EXPECT_EQ(same.triangles.size(), 12u);
    // A face exactly on the plane stays, and nothing is capped twice.
    const TriangleMesh flush = clip_mesh_to_box(
        box, Eigen::AlignedBox3d(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 1, 1)));
    EXPECT_NEAR(flush.area(), 6.0, 1e-12);
}

// Cross-check on seeded random boxes turned about z: the clipped volume equals the
// volume of the box's part inside, integrated independently on a fine grid.
TEST(MeshClip, RandomTurnedBoxesKeepTheirVolume) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int trial = 0; trial < 20; ++trial) {
        const Eigen::Vector3d half(0.5 + 0.4 * u(rng), 0.3 + 0.2 * u(rng),
                                   0.5 + 0.3 * u(rng));
        TriangleMesh m = box_mesh(-half, half);
        const Eigen::Matrix3d r =
            Eigen::AngleAxisd(u(rng) * 3.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
        const Eigen::Vector3d t(0.3 * u(rng), 0.3 * u(rng), 0.3 * u(rng));
        for (Eigen::Vector3d& v : m.vertices) v = r * v + t;
        const Eigen::AlignedBox3d room(Eigen::Vector3d(-0.4, -0.5, -0.3),
                                       Eigen::Vector3d(0.5, 0.3, 0.4));
        const double clipped = volume(clip_mesh_to_box(m, room));
        // Midpoint rule over the room: points inside the turned box.
        const int n = 60;
        int inside = 0;
        const Eigen::Vector3d step = room.sizes() / n;
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j)
                for (int k = 0; k < n; ++k) {
                    const Eigen::Vector3d p =
                        room.min() +
                        step.cwiseProduct(Eigen::Vector3d(i + 0.5, j + 0.5, k + 0.5));
                    const Eigen::Vector3d q = r.transpose() * (p - t);
                    inside += (q.cwiseAbs() - half).maxCoeff() <= 0.0;
                }
        const double grid = inside * step.prod();
        EXPECT_NEAR(clipped, grid, 0.02 * room.volume()) << "trial " << trial;
        EXPECT_GE(clipped, -1e-12);
    }
}

}  // namespace
}  // namespace deltaseek
