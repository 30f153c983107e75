#pragma once

#include <string>

#include "deltaseek/scenario.h"
#include "deltaseek/scene.h"

namespace deltaseek {

// The ground truth of a change scenario (reference-pipeline §1), as YAML with the
// reference's key order and PyYAML's floats (4.0e-06): schema_version, scenario_id, seed,
// frame_id, source (the manifest's block), summary{nominal_element_count,
// actual_element_count, deviation_count} and discrepancies[] in scenario order, each
// {id, type, element_id, element_class, severity, class (only when the change has
// one, as the reference writes it), magnitude, reference_pose, actual_pose,
// reference_geometry, actual_geometry}, poses and geometry null where absent. Magnitude:
// ‖translation‖ (displaced), ‖rotation‖ (rotated), max|f - 1| (resized), each rounded to
// 9 decimals as CPython's round(); 1.0 otherwise. `actual` is apply_scenario(nominal,
// scenario). An element with no ifc_class counts as IfcBuildingElementProxy, the
// reference's default. A mesh geometry's `file` is written relative to `out_dir` (the
// folder the ground truth goes to, as the worlds name it: sdf_world.h mesh_uri), so the
// file does not depend on the folder deltaseek ran in.
std::string ground_truth_yaml(const Scene& nominal, const Scenario& scenario,
                              const Scene& actual, const std::string& out_dir = "");

}  // namespace deltaseek
