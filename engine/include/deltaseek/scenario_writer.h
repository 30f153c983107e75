#pragma once

#include <string>

#include "deltaseek/scenario.h"

namespace deltaseek {

// The scenario as a `schema_version: 1` change scenario in the layout PyYAML's
// safe_dump(sort_keys=False) gives the reference's files (reference-pipeline §1, §4):
// block style, 2-space indent, list items `- ` at their key's indent, keys in the
// reference order (scenario{id, seed, description, density?, unexpected_rate?};
// deviations[]{id, type, target, severity, class?, translation | rotation |
// scale_factors | element{id, ifc_class, name, pose, geometry, material, static,
// collision}}), numbers as PyYAML writes floats (repr, 4e-06 as 4.0e-06). A sampled
// scenario therefore comes out byte for byte as the reference sampler writes it. Strings
// are plain where YAML reads them back as the same string, else quoted; unlike PyYAML no
// long line is folded. load_scenario() reads the text back to the same values; a mesh
// element's file is written as Geometry::mesh_file holds it.
std::string scenario_yaml(const Scenario& scenario);

// Writes scenario_yaml(scenario) to `path` through a temporary file and a rename.
void write_scenario(const Scenario& scenario, const std::string& path);

}  // namespace deltaseek
