#include "io/yaml_fields_yaml.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace deltaseek::yaml {

YAML::Node load_file(const std::string& path) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) throw InputError(path, "file not found");
    if (std::filesystem::is_directory(path, ec)) {
        throw InputError(path, "is a folder, expected a YAML file");
    }
    std::ifstream in(path);
    if (!in) throw InputError(path, "cannot open for reading");
    std::stringstream text;
    text << in.rdbuf();
    try {
        YAML::Node root = YAML::Load(text.str());
        if (!root.IsMap()) {
            throw InputError(path, root.IsNull() ? 0 : Fields::line_of(root),
                             root.IsNull() ? "empty file, expected a YAML map"
                                           : "expected a YAML map at the top level");
        }
        return root;
    } catch (const YAML::Exception& e) {
        throw InputError(path, e.mark.line + 1, "YAML syntax error: " + e.msg);
    }
}

Fields::Fields(std::string file, YAML::Node node, std::string context)
    : file_(std::move(file)), node_(std::move(node)), context_(std::move(context)) {}

int Fields::line_of(const YAML::Node& node) {
    const int line = node.Mark().line;
    return line >= 0 ? line + 1 : 0;
}

int Fields::schema_version(bool required) const {
    if (!required && !has("schema_version")) return 1;
    const int version = integer("schema_version");
    if (version != 1) {
        fail_at(this->required("schema_version"),
                "unknown schema_version " + std::to_string(version) +
                    " (this deltaseek reads version 1)");
    }
    return version;
}

void Fields::fail(const std::string& message) const { fail_at(node_, message); }

void Fields::fail_at(const YAML::Node& node, const std::string& message) const {
    const std::string prefix = context_.empty() ? "" : context_ + ": ";
    throw InputError(file_, line_of(node), prefix + message);
}

bool Fields::has(const std::string& key) const {
    return node_.IsMap() && node_[key].IsDefined() && !node_[key].IsNull();
}

YAML::Node Fields::required(const std::string& key) const {
    if (!node_.IsMap()) fail("expected a map with '" + key + "'");
    YAML::Node child = node_[key];
    if (!child.IsDefined() || child.IsNull()) fail("missing field '" + key + "'");
    return child;
}

Fields Fields::map(const std::string& key) const {
    YAML::Node child = required(key);
    if (!child.IsMap()) fail_at(child, "'" + key + "' must be a map");
    return Fields(file_, child, context_);
}

std::optional<Fields> Fields::optional_map(const std::string& key) const {
    if (!has(key)) return std::nullopt;
    return map(key);
}

std::vector<Fields> Fields::list_of_maps(const std::string& key) const {
    YAML::Node child = required(key);
    if (!child.IsSequence()) fail_at(child, "'" + key + "' must be a list");
    std::vector<Fields> items;
    for (const YAML::Node& item : child) {
        if (!item.IsMap()) fail_at(item, "each entry of '" + key + "' must be a map");
        items.emplace_back(file_, item, context_);
    }
    return items;
}

std::string Fields::string(const std::string& key) const {
    YAML::Node child = required(key);
    if (!child.IsScalar()) fail_at(child, "'" + key + "' must be text");
    return child.Scalar();
}

std::string Fields::string_or(const std::string& key, const std::string& fallback) const {
    return has(key) ? string(key) : fallback;
}

double Fields::to_number(const YAML::Node& value, const std::string& what) const {
    if (!value.IsScalar()) fail_at(value, what + " must be a number");
    double number = 0.0;
    try {
        number = value.as<double>();
    } catch (const YAML::Exception&) {
        fail_at(value, what + " must be a number, got '" + value.Scalar() + "'");
    }
    if (!std::isfinite(number)) {
        fail_at(value, what + " must be a finite number, got '" + value.Scalar() + "'");
    }
    return number;
}

double Fields::number(const std::string& key) const {
    return to_number(required(key), "'" + key + "'");
}

double Fields::number_or(const std::string& key, double fallback) const {
    return has(key) ? number(key) : fallback;
}

double Fields::positive(const std::string& key) const {
    const double value = number(key);
    if (value <= 0.0) {
        fail_at(required(key),
                "'" + key + "' must be > 0, got " + required(key).Scalar());
    }
    return value;
}

int Fields::integer(const std::string& key) const {
    YAML::Node child = required(key);
    const double value = to_number(child, "'" + key + "'");
    if (value != std::floor(value))
        fail_at(child, "'" + key + "' must be a whole number");
    return static_cast<int>(value);
}

int Fields::integer_or(const std::string& key, int fallback) const {
    return has(key) ? integer(key) : fallback;
}

bool Fields::boolean_or(const std::string& key, bool fallback) const {
    if (!has(key)) return fallback;
    YAML::Node child = required(key);
    try {
        return child.as<bool>();
    } catch (const YAML::Exception&) {
        fail_at(child,
                "'" + key + "' must be true or false, got '" + child.Scalar() + "'");
    }
}

Eigen::VectorXd Fields::numbers(const std::string& key, int count) const {
    return numbers_of(required(key), count, "'" + key + "'");
}

Eigen::VectorXd Fields::numbers_of(const YAML::Node& value, int count,
                                   const std::string& what) const {
    if (!value.IsSequence() || static_cast<int>(value.size()) != count) {
        const std::string got =
            value.IsSequence() ? std::to_string(value.size()) : std::string("no list");
        fail_at(value, what + " needs " + std::to_string(count) + " numbers, got " + got);
    }
    Eigen::VectorXd values(count);
    for (int i = 0; i < count; ++i) {
        values[i] = to_number(value[i], what + "[" + std::to_string(i) + "]");
    }
    return values;
}

Eigen::Vector3d Fields::vector3(const std::string& key) const { return numbers(key, 3); }

Eigen::Vector3d Fields::vector3_or(const std::string& key,
                                   const Eigen::Vector3d& fallback) const {
    return has(key) ? vector3(key) : fallback;
}

}  // namespace deltaseek::yaml
