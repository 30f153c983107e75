#pragma once

#include <string>

#include <yaml-cpp/yaml.h>

#include "deltaseek/scene.h"

namespace deltaseek::yaml_emit {

// How a number is written: the manifest writer's 9 decimals (manifest_number) or
// CPython's repr (python_repr, for the ground truth the reference writes in Python).
using NumberFormat = std::string (*)(double);

// 9 decimals, trailing zeros dropped but one kept (manifest_writer.h).
std::string manifest_number(double value);

// The blocks of a manifest, shared by the manifest writer and the ground-truth writer
// so the two cannot drift: source{...}, pose{xyz, rpy}, geometry{type, ...} and one
// element map. Each writes one YAML map at the emitter's position.
// A block sequence of numbers: [x, y, z] one per line.
void emit_vector(YAML::Emitter& out, const Eigen::Vector3d& values, NumberFormat number);
void emit_source(YAML::Emitter& out, const SceneSource& source, NumberFormat number);
void emit_pose(YAML::Emitter& out, const Pose& pose, NumberFormat number);
void emit_geometry(YAML::Emitter& out, const Geometry& geometry, NumberFormat number);
void emit_element(YAML::Emitter& out, const Element& element, NumberFormat number);

}  // namespace deltaseek::yaml_emit
