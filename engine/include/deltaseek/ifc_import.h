#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "deltaseek/mesh_io.h"
#include "deltaseek/scene.h"

namespace deltaseek {

enum class IfcGeometry {
    kObb,   // a box in each product's own placement frame (paper mode)
    kAabb,  // a world-aligned box (for comparison: inflates the rotated walls)
    kMesh,  // the product's triangles, with the openings assimp cuts
};

inline constexpr double kMinCutExtent = 0.25;  // metres

struct IfcImportOptions {
    IfcGeometry geometry = IfcGeometry::kObb;
    // Clip to this room: bounds x0 y0 x1 y1 and z_range z0 z1, metres, world frame.
    // Elements wholly outside are dropped; parent_elements is filled in.
    std::optional<SceneRoom> room;
    // A clipped element thinner than this along an axis the room cut is a sliver of
    // a neighbouring room poking through the boundary, and is dropped. 0.25 m
    // reproduces room_nominal.yaml (its slivers are 0.03 to 0.13 m; its thinnest
    // cut element keeps 2.2 m).
    double min_cut_extent = kMinCutExtent;
    std::vector<std::string> exclude_classes;  // e.g. "IfcStairFlight"
    std::string overlay;  // overlay file (load_overlay): elements added after clipping
    std::function<void(const std::string&)> progress;  // one line per step; may be empty
    // assimp reads in a child process stopped after this many seconds (the
    // reference building takes about half a second) ...
    double assimp_timeout_s = 600.0;
    // ... and allowed this much address space beyond what it inherits (RLIMIT_AS;
    // 0: no limit; not applied under AddressSanitizer).
    std::size_t assimp_address_space_bytes = std::size_t{4} << 30;
};

struct IfcImportResult {
    Scene scene;  // elements sorted by id; source filled in
    // kMesh: meshes[i] is the clipped surface of scene.elements[i] (world, metres,
    // z up), empty for overlay elements and in the box modes.
    std::vector<TriangleMesh> meshes;
    std::vector<std::string> warnings;  // one line each: a skipped product, by GlobalId
};

// Reads an IFC2X3 file with assimp and turns every product with a body (not
// openings, spaces or the spatial structure) into an element: id = GlobalId, the
// IFC class, the name as the file spells it. Doors and windows, whose bodies are
// mapped items below the product's node, keep them. Lengths are converted with the
// file's own length unit (IFCUNITASSIGNMENT) and assimp's y-up is turned back to z
// up, so the scene is in metres, z up. A product assimp cannot triangulate is
// skipped with a warning and counted in source.skipped_degenerate_products.
//
// The STEP text is checked first (scan_ifc_step: sections, parentheses, references,
// unique ids and GlobalIds); assimp then reads it in a child process (fork), which
// sends back only the products' frames and triangles.
//
// Throws InputError "FILE:LINE: what" or "FILE: what" when the file is missing, is
// not STEP text or not well-formed, is IFC4 or later (assimp reads IFC2X3 only), is
// truncated, repeats a GlobalId, makes assimp crash ("assimp failed reading the
// file (signal 11)"), run past the time or memory limit, or return coordinates
// that are not finite or beyond 1e6 m, holds no product with geometry, or the room
// holds no element. Thread-safe (one child process per call; fork copies only the
// calling thread, which in the child runs assimp alone).
IfcImportResult import_ifc(const std::string& path, const IfcImportOptions& options = {});

// Clips a box element to the room box in the element's own frame (the room's
// bounding box in that frame, intersected with the element's box); nullopt when
// nothing is left, or when an axis the room cut keeps less than min_cut_extent.
// Pose and size change, everything else is kept.
std::optional<Element> clip_box_to_room(const Element& element, const SceneRoom& room,
                                        double min_cut_extent = 0.0);

// True when a box cut from `full` to `clipped` (full extents, the same frame) is a
// sliver: some axis lost length and kept less than min_cut_extent.
bool is_sliver(const Eigen::Vector3d& full, const Eigen::Vector3d& clipped,
               double min_cut_extent);

// Reads an overlay file: `elements:` followed by a list of elements in the
// manifest's element schema (docs/model.md §2). Throws InputError with file and
// line.
std::vector<Element> load_overlay(const std::string& path);

// A file name for an element id: letters, digits and `_` kept, anything else
// (a GlobalId's `$`, for one) written as `-` and two hex digits, so different ids
// never share a file.
std::string mesh_file_stem(const std::string& id);

// The IFC reader deltaseek was linked with ("assimp 5.2.5"), for --version.
std::string ifc_reader_version();

}  // namespace deltaseek
