#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "deltaseek/from_string.h"
#include "deltaseek/scenario.h"
#include "deltaseek/scene.h"

namespace deltaseek {

// Study defaults a scene folder carries, so commands need no flags.
struct StudyDefaults {
    std::optional<std::array<double, 4>> room;  // candidate-pose rectangle x0 y0 x1 y1
    std::optional<Eigen::Vector2d> start;       // start = nearest candidate position
    double budget = 25.0;                       // route budget, metres
};

// What a file a bundle was read from is: the scene folder's scene.yaml (kScene,
// "scene"), the manifest ("manifest") or the scenario ("scenario").
enum class SourceRole { kScene, kManifest, kScenario };
const char* to_string(SourceRole role);
template <>
SourceRole from_string<SourceRole>(std::string_view text);

// A file a bundle was read from, for the provenance of its results.
struct SourceFile {
    SourceRole role = SourceRole::kManifest;
    std::string path;
};

// A nominal scene, its change scenario, the actual scene, and where they came from.
struct SceneBundle {
    std::string name;
    Scene nominal;
    Scenario scenario;
    Scene actual;
    StudyDefaults defaults;
    std::string robot_path;           // empty: the shipped default robot
    std::vector<SourceFile> sources;  // in reading order; mesh files are the elements'
};

// Reads a scene folder: DIR/scene.yaml names the manifest, the scenario, the robot
// and the study defaults (paths relative to DIR).
SceneBundle load_scene_folder(const std::string& dir);

// A manifest and an optional scenario given directly: no room (every free grid
// position of the scene), start at the scene's centre.
SceneBundle load_scene_files(const std::string& manifest, const std::string& scenario);

// The shipped data folder: $DELTASEEK_DATA_DIR, else the source tree's scenes/.
std::string shipped_scenes_dir();
std::string default_scene_dir();   // shipped_scenes_dir()/hall_b
std::string default_robot_path();  // shipped_scenes_dir()/robots/husky_a300_ur5e.yaml

}  // namespace deltaseek
