#pragma once

#include <Eigen/Geometry>

#include "deltaseek/mesh_io.h"

namespace deltaseek {

// Cuts a triangle mesh to the inside of an axis-aligned box, one face plane at a
// time (Sutherland-Hodgman on each triangle). Where a plane cuts through a closed
// shell, the cross-section is capped: the cut edges bound a region (even-odd rule)
// that is split into trapezoids and triangulated with the outward normal, so a
// clipped wall stays a closed solid. Open or self-overlapping input gets the
// even-odd caps of whatever edges the plane crosses. Points within 1e-9 m outside a
// plane count as inside.
TriangleMesh clip_mesh_to_box(const TriangleMesh& mesh, const Eigen::AlignedBox3d& box);

// One plane: keeps the side where sign * (p[axis] - value) <= 0 (sign = +1 keeps
// below, -1 keeps above), with caps as above.
TriangleMesh clip_mesh_by_plane(const TriangleMesh& mesh, int axis, double value,
                                double sign);

}  // namespace deltaseek
