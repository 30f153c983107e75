#include "deltaseek/ground_truth.h"

#include <algorithm>
#include <cmath>

#include <yaml-cpp/yaml.h>

#include "deltaseek/sdf_world.h"
#include "io/python_repr.h"
#include "io/pyyaml_scalar.h"
#include "scene/scene_emit_yaml.h"

namespace deltaseek {
namespace {

// reference-pipeline §1: the reference's default class for an element with none.
constexpr const char* kDefaultIfcClass = "IfcBuildingElementProxy";

// reference-pipeline §1: sqrt of the sum of squares, left to right, then round(x, 9).
double rounded_norm(const Eigen::Vector3d& v) {
    const double sum = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
    return python_round(std::sqrt(sum), 9);
}

double magnitude(const Change& change) {
    switch (change.type) {
        case ChangeType::kDisplaced:
            return rounded_norm(change.translation);
        case ChangeType::kRotated:
            return rounded_norm(change.rotation);
        case ChangeType::kResized: {
            double largest = 0.0;
            for (int i = 0; i < 3; ++i)
                largest = std::max(largest, std::abs(change.scale_factors[i] - 1.0));
            return python_round(largest, 9);
        }
        case ChangeType::kMissing:
        case ChangeType::kUnexpected:
            break;
    }
    return 1.0;
}

void emit_pose_or_null(YAML::Emitter& out, const Element* element) {
    if (element == nullptr) {
        out << YAML::Null;
        return;
    }
    yaml_emit::emit_pose(out, element->pose, pyyaml_float);
}

void emit_geometry_or_null(YAML::Emitter& out, const Element* element,
                           const std::string& out_dir) {
    if (element == nullptr) {
        out << YAML::Null;
        return;
    }
    Geometry geometry = element->geometry;
    if (geometry.type == GeometryType::kMesh)
        geometry.mesh_file = mesh_uri(geometry.mesh_file, out_dir);
    yaml_emit::emit_geometry(out, geometry, pyyaml_float);
}

void emit_discrepancy(YAML::Emitter& out, const Change& change, const Scene& nominal,
                      const Scene& actual, const std::string& out_dir) {
    const Element* reference =
        change.type == ChangeType::kUnexpected ? nullptr : nominal.find(change.target);
    const Element* now =
        change.type == ChangeType::kMissing ? nullptr : actual.find(change.target);
    const Element* either = reference != nullptr ? reference : now;
    std::string element_class = either != nullptr ? either->ifc_class : "";
    if (element_class.empty()) element_class = kDefaultIfcClass;
    out << YAML::BeginMap;
    yaml_emit::emit_text(out, "id", change.id);
    yaml_emit::emit_text(out, "type", to_string(change.type));
    yaml_emit::emit_text(out, "element_id", change.target);
    yaml_emit::emit_text(out, "element_class", element_class);
    out << YAML::Key << "severity" << YAML::Value << pyyaml_float(change.severity);
    // The reference writes `class` only when the scenario gives one (its ERS ground
    // truth has none, its Hall B ablation one has them, after severity).
    if (!change.observability_class.empty())
        yaml_emit::emit_text(out, "class", change.observability_class);
    out << YAML::Key << "magnitude" << YAML::Value << pyyaml_float(magnitude(change));
    out << YAML::Key << "reference_pose" << YAML::Value;
    emit_pose_or_null(out, reference);
    out << YAML::Key << "actual_pose" << YAML::Value;
    emit_pose_or_null(out, now);
    out << YAML::Key << "reference_geometry" << YAML::Value;
    emit_geometry_or_null(out, reference, out_dir);
    out << YAML::Key << "actual_geometry" << YAML::Value;
    emit_geometry_or_null(out, now, out_dir);
    out << YAML::EndMap;
}

}  // namespace

std::string ground_truth_yaml(const Scene& nominal, const Scenario& scenario,
                              const Scene& actual, const std::string& out_dir) {
    YAML::Emitter out;
    out.SetBoolFormat(YAML::TrueFalseBool);
    out.SetNullFormat(YAML::LowerNull);
    out.SetIndent(2);
    out << YAML::BeginMap;
    out << YAML::Key << "schema_version" << YAML::Value << 1;
    yaml_emit::emit_text(out, "scenario_id", scenario.id);
    out << YAML::Key << "seed" << YAML::Value << scenario.seed;
    yaml_emit::emit_text(out, "frame_id", nominal.frame_id);
    out << YAML::Key << "source" << YAML::Value;
    yaml_emit::emit_source(out, nominal.source, pyyaml_float);
    out << YAML::Key << "summary" << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "nominal_element_count" << YAML::Value << nominal.elements.size();
    out << YAML::Key << "actual_element_count" << YAML::Value << actual.elements.size();
    out << YAML::Key << "deviation_count" << YAML::Value << scenario.changes.size();
    out << YAML::EndMap;
    out << YAML::Key << "discrepancies" << YAML::Value << YAML::BeginSeq;
    for (const Change& change : scenario.changes)
        emit_discrepancy(out, change, nominal, actual, out_dir);
    out << YAML::EndSeq;
    out << YAML::EndMap;
    return std::string(out.c_str()) + "\n";
}

}  // namespace deltaseek
