#pragma once

#include <Eigen/Core>

#include "deltaseek/mesh_io.h"
#include "deltaseek/visibility_types.h"

namespace deltaseek {

// Samples per square metre of mesh surface. A 7.4 m x 2.55 m wall, both faces,
// gets about 600; a 1.98 m x 2.06 m door about 130 (a box gets 54 in paper mode).
inline constexpr double kMeshSamplesPerSquareMetre = 16.0;
// At most this many samples on one mesh (about 100 MB with their copies): 6e4 m^2 of
// surface at 16 a square metre, far beyond any building element.
inline constexpr double kMaxMeshSamples = 1e6;

struct MeshSampleOptions {
    double per_square_metre = kMeshSamplesPerSquareMetre;
    int min_samples = 1;  // a mesh with any area gets at least this many
};

// Surface samples of a mesh (SurfaceSamples): points[i] is a point on the surface
// (metres, the mesh's frame), normals[i] the unit normal of the triangle it lies on
// (outward for counter-clockwise triangles), triangle[i] that triangle; excluded_geometry
// is -1. Area-weighted and deterministic: the total is round(area * per_square_metre) (at
// least min_samples), shared out over the triangles by cumulative area, and within a
// triangle the points follow a fixed low-discrepancy (R2) sequence; the same mesh always
// gives the same samples, in triangle order. Triangles of zero area get none. Unlike a
// box, a mesh target is not convex: it stays in its own occluder set (a wall's reveal can
// hide part of its face), so a caller tests visibility of these samples against every
// mesh including the target's own, with the usual end clearance (docs/model.md §5.4)
// keeping a sample from hiding itself. Thread-safe. Throws std::length_error, giving the
// count and the limit, when the total would exceed kMaxMeshSamples.
SurfaceSamples sample_mesh_surface(const TriangleMesh& mesh,
                                   const MeshSampleOptions& options = {});

}  // namespace deltaseek
