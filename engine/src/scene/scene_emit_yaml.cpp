#include "scene/scene_emit_yaml.h"

#include <cmath>

#include "io/python_repr.h"
#include "io/pyyaml_scalar.h"

namespace deltaseek::yaml_emit {
namespace {

template <typename Vector>
void emit_numbers(YAML::Emitter& out, const Vector& values, NumberFormat number) {
    out << YAML::BeginSeq;
    for (int i = 0; i < static_cast<int>(values.size()); ++i) out << number(values[i]);
    out << YAML::EndSeq;
}

}  // namespace

// Values a person wrote (at most 9 decimals) read back exactly. A computed value keeps
// the reference layout's 9 decimals (round(x, 9)) when it is at least 1e-3 in size
// (the rounding moves it by at most 5e-10, a relative 5e-7); a smaller one keeps all
// its digits, so no small size is rounded to 0. Either is written as PyYAML writes it.
std::string manifest_number(double value) {
    const double rounded = python_round(value, 9);
    if (rounded != value && std::abs(value) < 1e-3) return pyyaml_float(value);
    return pyyaml_float(rounded == 0.0 ? 0.0 : rounded);  // no -0.0
}

void emit_text(YAML::Emitter& out, const char* key, const std::string& text) {
    out << YAML::Key << key << YAML::Value;
    if (!text.empty() && !pyyaml_reads_as_string(text)) out << YAML::SingleQuoted;
    out << text;
}

void emit_vector(YAML::Emitter& out, const Eigen::Vector3d& values, NumberFormat number) {
    emit_numbers(out, values, number);
}

void emit_source(YAML::Emitter& out, const SceneSource& s, NumberFormat number) {
    out << YAML::BeginMap;
    emit_text(out, "type", s.type);
    // An IFC import writes every field of the reference's IFC manifests; a synthetic
    // scene (generate storey) writes those of the reference's storey generator.
    const bool from_ifc = s.type == "ifc" || !s.file.empty() || !s.ifc_schema.empty();
    if (from_ifc) {
        emit_text(out, "file", s.file);
        emit_text(out, "ifc_schema", s.ifc_schema);
    }
    if (!s.generator.empty()) emit_text(out, "generator", s.generator);
    if (s.seed) out << YAML::Key << "seed" << YAML::Value << *s.seed;
    emit_text(out, "units", s.units);
    emit_text(out, "geometry_approximation", s.geometry_approximation);
    if (!s.layout.empty()) emit_text(out, "layout", s.layout);
    if (from_ifc || !s.origin_offset.isZero()) {
        out << YAML::Key << "origin_offset" << YAML::Value;
        emit_numbers(out, s.origin_offset, number);
    }
    if (from_ifc || s.skipped_degenerate_products != 0) {
        out << YAML::Key << "skipped_degenerate_products" << YAML::Value
            << s.skipped_degenerate_products;
    }
    if (s.room) {
        out << YAML::Key << "room" << YAML::Value << YAML::BeginMap;
        emit_text(out, "id", s.room->id);
        out << YAML::Key << "bounds" << YAML::Value;
        emit_numbers(out, s.room->bounds, number);
        out << YAML::Key << "z_range" << YAML::Value;
        emit_numbers(out, s.room->z_range, number);
        out << YAML::Key << "parent_elements" << YAML::Value << s.room->parent_elements;
        out << YAML::EndMap;
    }
    if (!s.notes.empty()) emit_text(out, "notes", s.notes);
    out << YAML::EndMap;
}

void emit_pose(YAML::Emitter& out, const Pose& pose, NumberFormat number) {
    out << YAML::BeginMap;
    out << YAML::Key << "xyz" << YAML::Value;
    emit_numbers(out, pose.xyz, number);
    out << YAML::Key << "rpy" << YAML::Value;
    emit_numbers(out, pose.rpy, number);
    out << YAML::EndMap;
}

void emit_geometry(YAML::Emitter& out, const Geometry& g, NumberFormat number) {
    out << YAML::BeginMap;
    emit_text(out, "type", to_string(g.type));
    switch (g.type) {
        case GeometryType::kBox:
        case GeometryType::kMesh:
            out << YAML::Key << "size" << YAML::Value;
            emit_numbers(out, g.size, number);
            if (g.type == GeometryType::kMesh) {
                emit_text(out, "file", g.mesh_file);
            }
            break;
        case GeometryType::kCylinder:
            out << YAML::Key << "radius" << YAML::Value << number(g.radius);
            out << YAML::Key << "length" << YAML::Value << number(g.length);
            break;
        case GeometryType::kSphere:
            out << YAML::Key << "radius" << YAML::Value << number(g.radius);
            break;
    }
    out << YAML::EndMap;
}

void emit_element(YAML::Emitter& out, const Element& e, NumberFormat number) {
    out << YAML::BeginMap;
    emit_text(out, "id", e.id);
    emit_text(out, "ifc_class", e.ifc_class);
    emit_text(out, "name", e.name);
    out << YAML::Key << "pose" << YAML::Value;
    emit_pose(out, e.pose, number);
    out << YAML::Key << "geometry" << YAML::Value;
    emit_geometry(out, e.geometry, number);
    out << YAML::Key << "material" << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "rgba" << YAML::Value;
    emit_numbers(out, e.rgba, number);
    out << YAML::EndMap;
    out << YAML::Key << "static" << YAML::Value << e.is_static;
    out << YAML::Key << "collision" << YAML::Value << e.collision;
    out << YAML::EndMap;
}

}  // namespace deltaseek::yaml_emit
