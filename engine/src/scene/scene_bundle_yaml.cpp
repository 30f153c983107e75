#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <system_error>

#include "deltaseek/manifest.h"
#include "deltaseek/scene_bundle.h"
#include "io/yaml_fields_yaml.h"

namespace deltaseek {
namespace {

namespace fs = std::filesystem;

Eigen::Vector2d scene_centre(const Scene& scene) {
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    for (const Element& e : scene.elements) sum += e.pose.xyz.head<2>();
    return scene.elements.empty() ? sum
                                  : sum / static_cast<double>(scene.elements.size());
}

// The file this code was loaded from: the shared library, or the executable it is linked
// into (a static library). Empty when the system cannot tell.
fs::path own_binary() {
    Dl_info info{};
    if (dladdr(reinterpret_cast<void*>(&shipped_scenes_dir), &info) == 0 ||
        info.dli_fname == nullptr) {
        return {};
    }
    fs::path binary = info.dli_fname;
    std::error_code error;
    if (!binary.is_absolute()) binary = fs::read_symlink("/proc/self/exe", error);
    return error ? fs::path() : binary;
}

// <prefix>/share/deltaseek beside <prefix>/lib or <prefix>/bin, when installed.
std::string installed_data_dir() {
    const fs::path binary = own_binary();
    if (binary.empty()) return {};
    for (const char* relative : {DELTASEEK_LIB_TO_DATA, "../share/deltaseek"}) {
        const fs::path dir = (binary.parent_path() / relative).lexically_normal();
        std::error_code error;
        if (fs::is_directory(dir / "hall_b", error)) return dir.string();
    }
    return {};
}

}  // namespace

std::string shipped_scenes_dir() {
    if (const char* dir = std::getenv("DELTASEEK_DATA_DIR"); dir != nullptr && *dir) {
        return dir;
    }
    if (std::string dir = installed_data_dir(); !dir.empty()) return dir;
    return std::string(DELTASEEK_SOURCE_DIR) + "/scenes";
}

std::string default_scene_dir() { return shipped_scenes_dir() + "/hall_b"; }

std::string default_robot_path() {
    return shipped_scenes_dir() + "/robots/husky_a300_ur5e.yaml";
}

SceneBundle load_scene_files(const std::string& manifest, const std::string& scenario) {
    SceneBundle bundle;
    bundle.nominal = load_manifest(manifest);
    bundle.sources.push_back({SourceRole::kManifest, manifest});
    bundle.name = fs::path(manifest).stem().string();
    if (!scenario.empty()) {
        bundle.scenario = load_scenario(scenario, bundle.nominal);
        bundle.sources.push_back({SourceRole::kScenario, scenario});
    }
    bundle.actual = apply_scenario(bundle.nominal, bundle.scenario);
    bundle.defaults.start = scene_centre(bundle.nominal);
    return bundle;
}

SceneBundle load_scene_folder(const std::string& dir) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) throw InputError(dir, "scene folder not found");
    const std::string path = (fs::path(dir) / "scene.yaml").string();
    const yaml::Fields root(path, yaml::load_file(path), "");
    root.schema_version();
    const auto relative = [&](const std::string& key) {
        const std::string name = root.string(key);
        // No system opens a longer path (PATH_MAX); say so here, at its line, rather
        // than echo it whole in "file not found".
        if (name.size() > 4096) {
            root.fail_at(root.required(key),
                         "'" + key + "' is not a file name: " + quote_value(name));
        }
        return (fs::path(dir) / name).lexically_normal().string();
    };
    SceneBundle bundle = load_scene_files(
        relative("manifest"), root.has("scenario") ? relative("scenario") : "");
    bundle.name = root.string_or("name", fs::path(dir).filename().string());
    bundle.sources.insert(bundle.sources.begin(), {SourceRole::kScene, path});
    if (root.has("robot")) bundle.robot_path = relative("robot");
    if (const auto study = root.optional_map("study")) {
        if (study->has("room")) {
            const Eigen::VectorXd room = study->numbers_in("room", 4, yaml::kCoordinate);
            if (room[0] >= room[2] || room[1] >= room[3]) {
                study->fail_at(study->required("room"), "room needs x0 < x1 and y0 < y1");
            }
            bundle.defaults.room =
                std::array<double, 4>{room[0], room[1], room[2], room[3]};
        }
        if (study->has("start"))
            bundle.defaults.start = study->numbers_in("start", 2, yaml::kCoordinate);
        // The command line's --budget bounds: a route longer than 1e6 m is a mistake.
        if (study->has("budget"))
            bundle.defaults.budget =
                study->number_in("budget", yaml::Range{0.01, 1e6, "m"});
    }
    return bundle;
}

}  // namespace deltaseek
