#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

namespace deltaseek {

// A triangle soup or indexed mesh: vertices in metres (world frame, z up, for the
// meshes the IFC importer writes), triangles as counter-clockwise vertex indices
// seen from outside.
struct TriangleMesh {
    std::vector<Eigen::Vector3d> vertices;
    std::vector<Eigen::Vector3i> triangles;

    bool empty() const { return triangles.empty(); }
    double area() const;  // square metres
};

// The mesh as a binary little-endian PLY (float32 x y z, uchar count + int32
// indices per face), the bytes write_ply() stores.
std::string ply_bytes(const TriangleMesh& mesh);

// Writes `mesh` to `path` through a temporary file and a rename. Throws InputError
// naming the path when it cannot be written.
void write_ply(const std::string& path, const TriangleMesh& mesh);

// Reads a PLY file (binary little- or big-endian or ascii) with float or double
// x y z and a `vertex_indices`/`vertex_index` face list; polygons are fanned into
// triangles. Throws InputError "FILE: what" for a missing file, an unknown format,
// a short file or an index out of range.
TriangleMesh read_ply(const std::string& path);

}  // namespace deltaseek
