#pragma once

#include <string>

#include <yaml-cpp/yaml.h>

#include "deltaseek/scene.h"

namespace deltaseek::yaml_emit {

// How a number is written: the manifest writer's 9 decimals (manifest_number) or all
// its digits (pyyaml_float, for the ground truth); both as PyYAML writes a float.
using NumberFormat = std::string (*)(double);

// round(value, 9) as PyYAML writes it: 9 decimals, trailing zeros dropped but one
// kept; 5e-05 as 5.0e-05 (manifest_writer.h).
std::string manifest_number(double value);

// `key: text`, the string written so that PyYAML reads back the same string:
// yaml-cpp quotes for syntax only and writes 123, 1.5, yes or 2001-12-14 plain,
// which PyYAML reads as a number, a bool or a date; those are single-quoted here.
void emit_text(YAML::Emitter& out, const char* key, const std::string& text);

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
