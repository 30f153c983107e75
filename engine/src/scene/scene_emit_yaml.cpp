#include "scene/scene_emit_yaml.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>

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
// the reference layout's 9 decimals when it is at least 1e-3 in size (the rounding
// moves it by at most 5e-10, a relative 5e-7); a smaller one is written in the
// shortest form that reads back exactly, so no small size is rounded to 0.
std::string manifest_number(double value) {
    char text[64];
    std::snprintf(text, sizeof text, "%.9f", value);
    if (std::strtod(text, nullptr) != value && std::abs(value) < 1e-3) {
        const auto end = std::to_chars(text, text + sizeof text, value).ptr;
        return std::string(text, end);
    }
    std::string s = text;
    while (s.size() > 2 && s.back() == '0' && s[s.size() - 2] != '.') s.pop_back();
    if (s == "-0.0") s = "0.0";
    return s;
}

void emit_vector(YAML::Emitter& out, const Eigen::Vector3d& values, NumberFormat number) {
    emit_numbers(out, values, number);
}

void emit_source(YAML::Emitter& out, const SceneSource& s, NumberFormat number) {
    out << YAML::BeginMap;
    out << YAML::Key << "type" << YAML::Value << s.type;
    // An IFC import writes every field of the reference's IFC manifests; a synthetic
    // scene (generate storey) writes those of the reference's storey generator.
    const bool from_ifc = s.type == "ifc" || !s.file.empty() || !s.ifc_schema.empty();
    if (from_ifc) {
        out << YAML::Key << "file" << YAML::Value << s.file;
        out << YAML::Key << "ifc_schema" << YAML::Value << s.ifc_schema;
    }
    if (!s.generator.empty())
        out << YAML::Key << "generator" << YAML::Value << s.generator;
    if (s.seed) out << YAML::Key << "seed" << YAML::Value << *s.seed;
    out << YAML::Key << "units" << YAML::Value << s.units;
    out << YAML::Key << "geometry_approximation" << YAML::Value
        << s.geometry_approximation;
    if (!s.layout.empty()) out << YAML::Key << "layout" << YAML::Value << s.layout;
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
        out << YAML::Key << "id" << YAML::Value << s.room->id;
        out << YAML::Key << "bounds" << YAML::Value;
        emit_numbers(out, s.room->bounds, number);
        out << YAML::Key << "z_range" << YAML::Value;
        emit_numbers(out, s.room->z_range, number);
        out << YAML::Key << "parent_elements" << YAML::Value << s.room->parent_elements;
        out << YAML::EndMap;
    }
    if (!s.notes.empty()) out << YAML::Key << "notes" << YAML::Value << s.notes;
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
    out << YAML::Key << "type" << YAML::Value << to_string(g.type);
    switch (g.type) {
        case GeometryType::kBox:
        case GeometryType::kMesh:
            out << YAML::Key << "size" << YAML::Value;
            emit_numbers(out, g.size, number);
            if (g.type == GeometryType::kMesh) {
                out << YAML::Key << "file" << YAML::Value << g.mesh_file;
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
    out << YAML::Key << "id" << YAML::Value << e.id;
    out << YAML::Key << "ifc_class" << YAML::Value << e.ifc_class;
    out << YAML::Key << "name" << YAML::Value << e.name;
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
