#pragma once

#include <string>

#include <Eigen/Core>

namespace deltaseek {

// The colour an element of `ifc_class` gets when a deltaseek program makes it (the
// IFC importer, the synthetic storey): the reference pipeline's class colour table
// (ifc_to_manifest.CLASS_COLORS, reference-pipeline.md §5), a class also taking the
// colour of a class its name starts with (IfcWallStandardCase that of IfcWall), and
// [0.65, 0.68, 0.72, 1.0] for every other class.
Eigen::Vector4d class_rgba(const std::string& ifc_class);

}  // namespace deltaseek
