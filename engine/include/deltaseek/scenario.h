#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "deltaseek/scene.h"

namespace deltaseek {

enum class ChangeType { kUnexpected, kMissing, kDisplaced, kRotated, kResized };

const char* to_string(ChangeType type);

// One deviation of the as-built site from the model (docs/model.md §2).
struct Change {
    std::string id;
    ChangeType type = ChangeType::kUnexpected;
    std::string observability_class;  // "trivial", "height", ...; empty if not given
    double severity = 0.0;
    std::string target;              // element id; for kUnexpected the new element's id
    std::optional<Element> element;  // kUnexpected only
    Eigen::Vector3d translation = Eigen::Vector3d::Zero();    // kDisplaced, world frame
    Eigen::Vector3d rotation = Eigen::Vector3d::Zero();       // kRotated, added to rpy
    Eigen::Vector3d scale_factors = Eigen::Vector3d::Ones();  // kResized
    int line = 0;
};

struct Scenario {
    std::string path;
    std::string id;
    int seed = 0;
    std::string description;
    std::optional<double> density;          // sampled scenarios (generate scenario)
    std::optional<double> unexpected_rate;  // sampled scenarios
    std::vector<Change> changes;            // scenario order
};

// Reads a change scenario and checks it against the nominal scene: unknown change
// type, a target that does not exist, two changes on one element, an unexpected
// element whose id is already taken, and every field error of load_manifest.
Scenario load_scenario(const std::string& path, const Scene& nominal);

// The actual (as-built) scene: the nominal one with every change applied.
Scene apply_scenario(const Scene& nominal, const Scenario& scenario);

}  // namespace deltaseek
