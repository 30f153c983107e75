#pragma once

#include <string>

#include "deltaseek/scene.h"

namespace deltaseek {

// The scene as a `schema_version: 1` manifest in the reference schema
// (docs/model.md §2): source{type, file, ifc_schema, units,
// geometry_approximation, origin_offset, skipped_degenerate_products, room{id,
// bounds, z_range, parent_elements}, notes}, world{name, frame_id, gravity},
// elements[]{id, ifc_class, name, pose{xyz, rpy}, geometry{type, size, ...},
// material{rgba}, static, collision}. Numbers are written with 9 decimals
// (trailing zeros dropped) as PyYAML writes floats (1.0, 5.0e-05), and strings
// PyYAML would read as a number, a bool or a date are quoted ('1200'), so PyYAML and
// load_manifest() give the values back (numbers to 1e-9). A mesh element keeps its box
// `size` and writes `file: Geometry::mesh_file` as given (relative to the manifest's
// folder).
std::string manifest_yaml(const Scene& scene);

// Writes manifest_yaml(scene) to `path` through a temporary file and a rename.
void write_manifest(const Scene& scene, const std::string& path);

}  // namespace deltaseek
