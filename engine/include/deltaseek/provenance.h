#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "deltaseek/robot.h"
#include "deltaseek/scene_bundle.h"

namespace deltaseek {

// A file a result was computed from.
struct InputFile {
    std::string role;    // "scene", "manifest", "scenario", "robot", "mesh", "ifc", ...
    std::string path;    // provenance_path() of the file read
    std::string sha256;  // lowercase hex of the file's bytes
};

// One option that changes results, with its value as used (defaults included).
using OptionValue =
    std::variant<bool, std::int64_t, double, std::string, std::vector<double>>;

// Where a JSON output came from: every JSON document starts with it
// (docs/schemas/provenance.schema.json).
struct Provenance {
    std::string command;  // "study", "sweep", ...
    std::vector<InputFile> inputs;
    std::vector<std::pair<std::string, OptionValue>> options;

    void add_file(const std::string& role, const std::string& path);  // hashes it
    void add_option(const std::string& name, OptionValue value);
};

// The scene's files (scene.yaml, manifest, scenario, the mesh files its elements
// name) and the robot's, hashed, in that order.
Provenance provenance_of(const std::string& command, const SceneBundle& bundle,
                         const Robot& robot);

// A path as provenance stores it, so that the same command run from the same place
// in two checkouts writes the same bytes: lexically normalised; relative to the
// working folder when given relative or when inside the working folder; else absolute.
std::string provenance_path(const std::string& path);

// SHA-256 of a file's bytes as lowercase hex; InputError when it cannot be read.
std::string sha256_of_file(const std::string& path);
std::string sha256_of(const std::string& bytes);

}  // namespace deltaseek
