#pragma once

// Typed, located access to yaml-cpp nodes: every failure throws InputError with
// the file and the 1-based line of the offending node (yaml-cpp's Mark is 0-based).

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>
#include <Eigen/Core>

#include "deltaseek/error.h"

namespace deltaseek::yaml {

// Loads and parses a file; missing file, syntax errors, nesting deeper than
// kMaxNesting, a second document and a mapping key given twice (yaml-cpp would keep
// one of them silently) become InputError.
YAML::Node load_file(const std::string& path);

// deltaseek files nest 5 levels deep; yaml-cpp's parser recurses once per level.
inline constexpr int kMaxNesting = 64;

// The values a number may take, both ends included; `unit` follows it in messages.
struct Range {
    double lo;
    double hi;
    const char* unit;
};

// Scene coordinates: a building is far smaller than 1e6 m, and a grid over a scene
// 1e6 m wide is already refused by its size bound, so larger values are mistakes.
inline constexpr Range kCoordinate{-1e6, 1e6, "m"};
// Sizes and lengths: 1 micrometre to 1e6 m. Below 1e-6 m an element is no obstacle
// any sensor could see, and the manifest's 9 decimals would round it towards 0.
inline constexpr Range kLength{1e-6, 1e6, "m"};
// Angles: two turns either way; a larger value is more likely degrees than radians.
inline constexpr Range kAngle{-4.0 * 3.14159265358979323846, 4.0 * 3.14159265358979323846,
                              "rad"};
// Colour channels.
inline constexpr Range kUnit{0.0, 1.0, ""};

class Fields {
  public:
    Fields(std::string file, YAML::Node node, std::string context);

    const std::string& file() const { return file_; }
    const YAML::Node& node() const { return node_; }
    int line() const { return line_of(node_); }

    static int line_of(const YAML::Node& node);

    // The map child `key`, or a located error naming it when absent.
    YAML::Node required(const std::string& key) const;
    bool has(const std::string& key) const;

    Fields map(const std::string& key) const;  // required child that must be a map
    std::optional<Fields> optional_map(const std::string& key) const;
    std::vector<Fields> list_of_maps(const std::string& key) const;

    std::string string(const std::string& key) const;
    std::string string_or(const std::string& key, const std::string& fallback) const;
    double number(const std::string& key) const;
    double number_or(const std::string& key, double fallback) const;
    double positive(const std::string& key) const;
    // A number within `range`, else a located error giving the range.
    double number_in(const std::string& key, const Range& range) const;
    double number_in_or(const std::string& key, const Range& range,
                        double fallback) const;
    // A whole number that fits an int.
    int integer(const std::string& key) const;
    int integer_or(const std::string& key, int fallback) const;
    bool boolean_or(const std::string& key, bool fallback) const;
    Eigen::VectorXd numbers(const std::string& key, int count) const;
    // A list node of exactly `count` finite numbers; `what` names it in messages.
    Eigen::VectorXd numbers_of(const YAML::Node& value, int count,
                               const std::string& what) const;
    // As numbers / numbers_of, each number within `range`.
    Eigen::VectorXd numbers_in(const std::string& key, int count,
                               const Range& range) const;
    Eigen::VectorXd numbers_of(const YAML::Node& value, int count,
                               const std::string& what, const Range& range) const;
    Eigen::Vector3d vector3(const std::string& key) const;
    Eigen::Vector3d vector3_or(const std::string& key,
                               const Eigen::Vector3d& fallback) const;
    Eigen::Vector3d vector3_in(const std::string& key, const Range& range) const;
    Eigen::Vector3d vector3_in_or(const std::string& key, const Range& range,
                                  const Eigen::Vector3d& fallback) const;

    // The schema_version every deltaseek file carries: version 1, the only one this
    // deltaseek reads. Absent: a located error when required, else 1.
    int schema_version(bool required = true) const;

    [[noreturn]] void fail(const std::string& message) const;
    [[noreturn]] void fail_at(const YAML::Node& node, const std::string& message) const;

  private:
    double to_number(const YAML::Node& value, const std::string& what) const;
    double to_number_in(const YAML::Node& value, const std::string& what,
                        const Range& range) const;

    std::string file_;
    YAML::Node node_;
    std::string context_;  // "element 'rack_A'": prefixes every message
};

}  // namespace deltaseek::yaml
