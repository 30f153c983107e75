#include "deltaseek/mesh_io.h"

#include <fstream>

#include <gtest/gtest.h>

#include "deltaseek/error.h"
#include "test_paths.h"

namespace deltaseek {
namespace {

TriangleMesh unit_square() {
    TriangleMesh m;
    m.vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    m.triangles = {{0, 1, 2}, {0, 2, 3}};
    return m;
}

TEST(MeshIo, RoundTripsBinaryPly) {
    TriangleMesh m = unit_square();
    m.vertices[2] = {1.25, 1.5, -0.125};  // exact in float
    const std::string path = test::write_temp_file("mesh/square.ply", "");
    write_ply(path, m);
    const TriangleMesh back = read_ply(path);
    ASSERT_EQ(back.vertices.size(), 4u);
    ASSERT_EQ(back.triangles.size(), 2u);
    EXPECT_EQ(back.vertices[2], m.vertices[2]);
    EXPECT_EQ(back.triangles[1], m.triangles[1]);
    // Header (by hand): 4 vertices, 2 faces; body 4 * 12 + 2 * 13 bytes.
    const std::string bytes = ply_bytes(m);
    const std::size_t body = bytes.find("end_header\n") + 11;
    EXPECT_EQ(bytes.size() - body, 4u * 12u + 2u * 13u);
}

TEST(MeshIo, ReadsAsciiQuads) {
    const std::string path = test::write_temp_file(
        "mesh/quad.ply",
        "ply\nformat ascii 1.0\nelement vertex 4\nproperty double x\nproperty double y\n"
        "property double z\nproperty uchar red\nelement face 1\n"
        "property list uchar int vertex_index\nend_header\n"
        "0 0 0 1\n2 0 0 1\n2 3 0 1\n0 3 0 1\n4 0 1 2 3\n");
    const TriangleMesh m = read_ply(path);
    ASSERT_EQ(m.triangles.size(), 2u);  // the quad fanned
    EXPECT_DOUBLE_EQ(m.area(), 6.0);
}

TEST(MeshIo, Errors) {
    EXPECT_THROW(read_ply(test::source_dir() + "/no/such.ply"), InputError);
    const std::string not_ply = test::write_temp_file("mesh/not.ply", "solid x\n");
    EXPECT_THROW(read_ply(not_ply), InputError);
    std::string bytes = ply_bytes(unit_square());
    bytes.resize(bytes.size() - 5);
    const std::string cut = test::write_temp_file("mesh/cut.ply", "");
    std::ofstream(cut, std::ios::binary) << bytes;
    try {
        read_ply(cut);
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos);
    }
    const std::string bad_index = test::write_temp_file(
        "mesh/bad_index.ply",
        "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
        "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
        "end_header\n0 0 0\n3 0 0 7\n");
    EXPECT_THROW(read_ply(bad_index), InputError);
}

}  // namespace
}  // namespace deltaseek
