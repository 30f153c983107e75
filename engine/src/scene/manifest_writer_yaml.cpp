#include "deltaseek/manifest_writer.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include <yaml-cpp/yaml.h>

#include "deltaseek/atomic_file.h"

namespace deltaseek {
namespace {

// 9 decimals, trailing zeros dropped but one kept: 1.275, 0.0, -1.586517708. Values
// a person wrote (at most 9 decimals) read back exactly. A computed value keeps the
// reference layout's 9 decimals when it is at least 1e-3 in size (the rounding moves
// it by at most 5e-10, a relative 5e-7); a smaller one is written in the shortest
// form that reads back exactly, so no small size is rounded to 0.
std::string number(double value) {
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

template <typename Vector>
void emit_numbers(YAML::Emitter& out, const Vector& values) {
    out << YAML::BeginSeq;
    for (int i = 0; i < static_cast<int>(values.size()); ++i) out << number(values[i]);
    out << YAML::EndSeq;
}

const char* geometry_name(GeometryType type) {
    switch (type) {
        case GeometryType::kBox:
            return "box";
        case GeometryType::kCylinder:
            return "cylinder";
        case GeometryType::kSphere:
            return "sphere";
        case GeometryType::kMesh:
            return "mesh";
    }
    return "box";
}

void emit_element(YAML::Emitter& out, const Element& e) {
    out << YAML::BeginMap;
    out << YAML::Key << "id" << YAML::Value << e.id;
    out << YAML::Key << "ifc_class" << YAML::Value << e.ifc_class;
    out << YAML::Key << "name" << YAML::Value << e.name;
    out << YAML::Key << "pose" << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "xyz" << YAML::Value;
    emit_numbers(out, e.pose.xyz);
    out << YAML::Key << "rpy" << YAML::Value;
    emit_numbers(out, e.pose.rpy);
    out << YAML::EndMap;
    out << YAML::Key << "geometry" << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "type" << YAML::Value << geometry_name(e.geometry.type);
    switch (e.geometry.type) {
        case GeometryType::kBox:
        case GeometryType::kMesh:
            out << YAML::Key << "size" << YAML::Value;
            emit_numbers(out, e.geometry.size);
            if (e.geometry.type == GeometryType::kMesh) {
                out << YAML::Key << "file" << YAML::Value << e.geometry.mesh_file;
            }
            break;
        case GeometryType::kCylinder:
            out << YAML::Key << "radius" << YAML::Value << number(e.geometry.radius);
            out << YAML::Key << "length" << YAML::Value << number(e.geometry.length);
            break;
        case GeometryType::kSphere:
            out << YAML::Key << "radius" << YAML::Value << number(e.geometry.radius);
            break;
    }
    out << YAML::EndMap;
    out << YAML::Key << "material" << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "rgba" << YAML::Value;
    emit_numbers(out, e.rgba);
    out << YAML::EndMap;
    out << YAML::Key << "static" << YAML::Value << e.is_static;
    out << YAML::Key << "collision" << YAML::Value << e.collision;
    out << YAML::EndMap;
}

}  // namespace

std::string manifest_yaml(const Scene& scene) {
    YAML::Emitter out;
    out.SetBoolFormat(YAML::TrueFalseBool);
    out.SetIndent(2);
    out << YAML::BeginMap;
    out << YAML::Key << "schema_version" << YAML::Value << scene.schema_version;
    const SceneSource& s = scene.source;
    out << YAML::Key << "source" << YAML::Value << YAML::BeginMap;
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
        emit_numbers(out, s.origin_offset);
    }
    if (from_ifc || s.skipped_degenerate_products != 0) {
        out << YAML::Key << "skipped_degenerate_products" << YAML::Value
            << s.skipped_degenerate_products;
    }
    if (s.room) {
        out << YAML::Key << "room" << YAML::Value << YAML::BeginMap;
        out << YAML::Key << "id" << YAML::Value << s.room->id;
        out << YAML::Key << "bounds" << YAML::Value;
        emit_numbers(out, s.room->bounds);
        out << YAML::Key << "z_range" << YAML::Value;
        emit_numbers(out, s.room->z_range);
        out << YAML::Key << "parent_elements" << YAML::Value << s.room->parent_elements;
        out << YAML::EndMap;
    }
    if (!s.notes.empty()) out << YAML::Key << "notes" << YAML::Value << s.notes;
    out << YAML::EndMap;
    out << YAML::Key << "world" << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "name" << YAML::Value << scene.world_name;
    out << YAML::Key << "frame_id" << YAML::Value << scene.frame_id;
    out << YAML::Key << "gravity" << YAML::Value;
    emit_numbers(out, scene.gravity);
    out << YAML::EndMap;
    out << YAML::Key << "elements" << YAML::Value << YAML::BeginSeq;
    for (const Element& e : scene.elements) emit_element(out, e);
    out << YAML::EndSeq;
    out << YAML::EndMap;
    return std::string(out.c_str()) + "\n";
}

void write_manifest(const Scene& scene, const std::string& path) {
    write_file_atomically(path, manifest_yaml(scene));
}

}  // namespace deltaseek
