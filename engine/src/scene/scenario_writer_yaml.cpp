#include "deltaseek/scenario_writer.h"

#include <string>

#include "io/atomic_file.h"
#include "io/pyyaml_scalar.h"

namespace deltaseek {
namespace {

class Writer {
  public:
    void key(int indent, const char* name) {
        out_.append(static_cast<std::size_t>(indent), ' ');
        out_ += name;
        out_ += ':';
    }
    // `name: value` on one line; an item's first key comes after its "- ".
    void text(int indent, const char* name, const std::string& value) {
        key(indent, name);
        out_ += ' ' + pyyaml_string(value) + '\n';
    }
    void number(int indent, const char* name, double value) {
        key(indent, name);
        out_ += ' ' + pyyaml_float(value) + '\n';
    }
    void integer(int indent, const char* name, long long value) {
        key(indent, name);
        out_ += ' ' + std::to_string(value) + '\n';
    }
    void boolean(int indent, const char* name, bool value) {
        key(indent, name);
        out_ += value ? " true\n" : " false\n";
    }
    // A list of numbers: PyYAML writes block sequences in a mapping at the key's
    // own indent.
    template <typename Vector>
    void numbers(int indent, const char* name, const Vector& values) {
        key(indent, name);
        out_ += '\n';
        for (Eigen::Index i = 0; i < values.size(); ++i) {
            out_.append(static_cast<std::size_t>(indent), ' ');
            out_ += "- " + pyyaml_float(values[i]) + '\n';
        }
    }
    void open(int indent, const char* name) {
        key(indent, name);
        out_ += '\n';
    }
    // Starts a list item: "- " at `indent`, its first key written by the next call
    // with indent 0.
    void item(int indent) {
        out_.append(static_cast<std::size_t>(indent), ' ');
        out_ += "- ";
    }
    void raw(const std::string& text) { out_ += text; }
    const std::string& str() const { return out_; }

  private:
    std::string out_;
};

void write_element(Writer& w, int indent, const Element& e) {
    w.text(indent, "id", e.id);
    w.text(indent, "ifc_class", e.ifc_class);
    w.text(indent, "name", e.name);
    w.open(indent, "pose");
    w.numbers(indent + 2, "xyz", e.pose.xyz);
    w.numbers(indent + 2, "rpy", e.pose.rpy);
    w.open(indent, "geometry");
    w.text(indent + 2, "type", to_string(e.geometry.type));
    switch (e.geometry.type) {
        case GeometryType::kBox:
            w.numbers(indent + 2, "size", e.geometry.size);
            break;
        case GeometryType::kMesh:
            w.numbers(indent + 2, "size", e.geometry.size);
            w.text(indent + 2, "file", e.geometry.mesh_file);
            break;
        case GeometryType::kCylinder:
            w.number(indent + 2, "radius", e.geometry.radius);
            w.number(indent + 2, "length", e.geometry.length);
            break;
        case GeometryType::kSphere:
            w.number(indent + 2, "radius", e.geometry.radius);
            break;
    }
    w.open(indent, "material");
    w.numbers(indent + 2, "rgba", e.rgba);
    w.boolean(indent, "static", e.is_static);
    w.boolean(indent, "collision", e.collision);
}

void write_change(Writer& w, const Change& c) {
    constexpr int kIndent = 2;  // an item's keys after "- "
    w.item(0);
    w.text(0, "id", c.id);
    w.text(kIndent, "type", to_string(c.type));
    if (c.type != ChangeType::kUnexpected) w.text(kIndent, "target", c.target);
    w.number(kIndent, "severity", c.severity);
    if (!c.observability_class.empty()) w.text(kIndent, "class", c.observability_class);
    switch (c.type) {
        case ChangeType::kDisplaced:
            w.numbers(kIndent, "translation", c.translation);
            break;
        case ChangeType::kRotated:
            w.numbers(kIndent, "rotation", c.rotation);
            break;
        case ChangeType::kResized:
            w.numbers(kIndent, "scale_factors", c.scale_factors);
            break;
        case ChangeType::kUnexpected:
            if (c.element) {
                w.open(kIndent, "element");
                write_element(w, kIndent + 2, *c.element);
            }
            break;
        case ChangeType::kMissing:
            break;
    }
}

}  // namespace

std::string scenario_yaml(const Scenario& scenario) {
    Writer w;
    w.integer(0, "schema_version", 1);
    w.open(0, "scenario");
    w.text(2, "id", scenario.id);
    w.integer(2, "seed", scenario.seed);
    w.text(2, "description", scenario.description);
    if (scenario.density) w.number(2, "density", *scenario.density);
    if (scenario.unexpected_rate)
        w.number(2, "unexpected_rate", *scenario.unexpected_rate);
    if (scenario.changes.empty()) {
        w.raw("deviations: []\n");
        return w.str();
    }
    w.open(0, "deviations");
    for (const Change& change : scenario.changes) write_change(w, change);
    return w.str();
}

void write_scenario(const Scenario& scenario, const std::string& path) {
    write_file_atomically(path, scenario_yaml(scenario));
}

}  // namespace deltaseek
