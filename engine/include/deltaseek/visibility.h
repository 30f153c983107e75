#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "deltaseek/mesh_io.h"
#include "deltaseek/robot.h"
#include "deltaseek/scene.h"
#include "deltaseek/visibility_types.h"

namespace deltaseek {

// docs/model.md §5.1: a 3 x 3 grid per face at (-2/3, 0, +2/3) of the half extents.
inline constexpr int kSamplesPerBox = 54;
// docs/model.md §5: an observation is admissible when V >= 0.05.
inline constexpr double kAdmissibleVisibility = 0.05;

// True when V >= threshold. V is a ratio of sample counts (for a box, V >= 0.05
// means 3 of 54 samples); the tolerance, far below one sample's share, keeps
// exact ratios such as 3/60 admissible whatever the rounding.
bool is_admissible(double visibility, double threshold = kAdmissibleVisibility);

// The element's paper-mode box.
OrientedBox oriented_box(const Element& element);

// 54 samples of a box, world frame, outward unit normals, faces in the order +x, -x,
// +y, -y, +z, -z.
SurfaceSamples box_samples(const OrientedBox& box);

// The element's triangles, world frame: `file` (its mesh file as read) moved by
// element.geometry.world_from_file.
TriangleMesh world_mesh(const Element& element, const TriangleMesh& file);

// What a camera must see of `element`, world frame, the one rule for the engine and the
// change evidence. Box, cylinder, sphere: the 54 samples of oriented_box(element),
// excluded_geometry = own_geometry (docs/model.md §5.4: a box is never its own
// occluder; -1 for an element that is not among the occluders). Mesh: the
// sample_mesh_surface samples of world_mesh(element, *file), excluded_geometry = -1
// whatever own_geometry (a mesh may hide part of itself, see mesh_samples.h). `file` is
// needed for a mesh element (std::invalid_argument naming the element when null) and
// ignored otherwise. V is visible samples / size().
SurfaceSamples element_target_samples(const Element& element, int own_geometry,
                                      const TriangleMesh* file = nullptr);

// The camera model of docs/model.md §3 and §5 for these intrinsics.
CameraModel camera_model(const CameraIntrinsics& intrinsics);

struct VisibilityOptions {
    VisibilityBackend backend = VisibilityBackend::kEmbree;
    int threads = 1;
};

// One scene's occluders, built once: each element enters as its box (paper mode) or,
// for mesh elements, as its triangles (read_ply, once per file, moved by
// world_from_file). Kernel geometry ids put the boxes first, in scene order, then the
// meshes, so in a mixed scene an element index is not its geometry id: see
// geometry_id(). Every query is const and thread-safe. Throws InputError for a mesh
// file that cannot be read or has no area.
class VisibilityEngine {
  public:
    VisibilityEngine(const Scene& scene, VisibilityOptions options = {});
    // The same, with mesh files already in memory, keyed by Geometry::mesh_file as the
    // scene spells it (an import_ifc result before it is written, say): those are not
    // read from disk.
    VisibilityEngine(const Scene& scene, std::map<std::string, TriangleMesh> mesh_files,
                     VisibilityOptions options = {});
    ~VisibilityEngine();
    VisibilityEngine(VisibilityEngine&&) noexcept;
    VisibilityEngine& operator=(VisibilityEngine&&) noexcept;

    // Row t, column p: samples of targets[t] visible from cameras[p]. Throws
    // std::runtime_error naming the kernel status when the kernel refuses the input.
    // One kernel call: the targets are converted to the kernels' layout once.
    CountMatrix visible_samples(std::span<const SurfaceSamples> targets,
                                std::span<const Eigen::Isometry3d> cameras,
                                const CameraModel& camera,
                                VisibilityStats* stats = nullptr) const;

    // element_target_samples() of scene element i: a box excludes its own geometry, a
    // mesh excludes nothing. ArgumentError "element: 14 is out of range [0, 14)" for a
    // bad index.
    SurfaceSamples element_samples(std::int64_t element) const;

    // The mesh file at `path` as read (file frame): one this engine's scene uses, or
    // another (the nominal mesh a change removed), read on first use and kept.
    // Thread-safe; the reference stays valid for the engine's lifetime. Throws InputError
    // when the file cannot be read.
    const TriangleMesh& mesh_file(const std::string& path) const;

    // Kernel geometry id of scene element i. ArgumentError for a bad index, as above.
    int geometry_id(std::int64_t element) const;

    int element_count() const;
    int mesh_count() const;  // elements entered as triangles

  private:
    friend struct VisibilityKernelAccess;  // engine/src/visibility/kernel_types.h
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace deltaseek
