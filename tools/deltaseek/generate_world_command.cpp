// deltaseek generate world: a manifest and its change scenario -> the nominal and the
// deviated Gazebo SDF worlds and the ground truth (reference-pipeline §2-3).
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include <deltaseek/deltaseek.h>
#include <deltaseek/ground_truth.h>
#include <deltaseek/sdf_world.h>

#include "io/atomic_file.h"

#include "generate_command.h"

namespace deltaseek::cli {
namespace {

namespace fs = std::filesystem;

// reference-pipeline §1: the world name of a manifest that gives none.
constexpr const char* kDefaultWorldName = "deltaseek_nominal";

struct WorldOptions {
    std::string manifest;
    std::string scenario;
    std::string scene_dir;
    std::string out;
};

// The id names the output files, so it must be one plain file-name part.
void check_file_id(const std::string& id, const std::string& where) {
    const bool plain = !id.empty() && id.front() != '.' &&
                       id.find_first_not_of(
                           "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz"
                           "0123456789_.-") == std::string::npos;
    if (!plain) {
        throw InputError(where, "id '" + id +
                                    "' cannot name the output files: use letters, "
                                    "digits, '_', '-' and '.' (not first)");
    }
}

void run(const WorldOptions& options) {
    if (options.manifest.empty() && options.scene_dir.empty()) {
        throw InputError("--manifest", "is required (or --scene DIR)");
    }
    const SceneBundle bundle = options.manifest.empty()
                                   ? load_scene_folder(options.scene_dir)
                                   : load_scene_files(options.manifest, options.scenario);
    const std::string manifest_path = bundle.nominal.path;
    if (bundle.nominal.elements.empty()) {
        throw InputError(manifest_path,
                         "the manifest has no elements: a world needs one");
    }
    const bool has_scenario = !bundle.scenario.path.empty();
    // Without a scenario: the nominal world only, named after the manifest's file.
    const std::string id =
        has_scenario ? bundle.scenario.id : fs::path(manifest_path).stem().string();
    check_file_id(id, has_scenario ? bundle.scenario.path : manifest_path);
    const std::string world = bundle.nominal.world_name.empty()
                                  ? std::string(kDefaultWorldName)
                                  : bundle.nominal.world_name;

    FileSet files;
    std::vector<std::string> written;
    const auto add_world = [&](const Scene& scene, const std::string& suffix,
                               const std::string& world_name) {
        SdfOptions sdf;
        sdf.out_dir = options.out;
        sdf.mesh_folder = id + "_" + suffix + "_meshes";
        SdfWorld result = sdf_world(bundle.nominal, scene.elements, world_name, sdf);
        const std::string name = id + "_" + suffix + ".sdf";
        files.emplace_back(name, std::move(result.sdf));
        for (auto& mesh : result.meshes) files.push_back(std::move(mesh));
        written.push_back(name);
    };
    add_world(bundle.nominal, "nominal", world);
    std::string gazebo_world = world;
    if (has_scenario) {
        gazebo_world = world + "_" + id;
        add_world(bundle.actual, "deviated", gazebo_world);
        const std::string name = id + "_ground_truth.yaml";
        files.emplace_back(name, ground_truth_yaml(bundle.nominal, bundle.scenario,
                                                   bundle.actual, options.out));
        written.push_back(name);
    }
    write_folder_atomically(options.out, files);
    for (const std::string& name : written)
        std::cout << (fs::path(options.out) / name).string() << "\n";
    std::cout << "Gazebo world: " << gazebo_world << "\n";
}

void setup(CLI::App& generate) {
    auto options = std::make_shared<WorldOptions>();
    CLI::App* command = generate.add_subcommand(
        "world",
        "Gazebo SDF 1.10 worlds and their ground truth, as the reference's "
        "generate_benchmark writes them: ID_nominal.sdf (the manifest's elements, world "
        "name = the manifest's world name), ID_deviated.sdf (the scenario applied, world "
        "name WORLD_ID) and ID_ground_truth.yaml (every change with its magnitude and "
        "its reference and actual pose and geometry), ID = the scenario id. Without a "
        "scenario only ID_nominal.sdf is written, ID = the manifest's file name without "
        "its extension. Mesh elements name their PLY file relative to --out. The same "
        "input gives the same bytes; a failure writes nothing (docs/generate.md).");
    auto* manifest = command
                         ->add_option("--manifest", options->manifest,
                                      "Scene manifest YAML (schema_version 1)")
                         ->check(CLI::ExistingFile);
    command
        ->add_option("--scenario", options->scenario,
                     "Change scenario YAML applied to --manifest (deviations[])")
        ->check(CLI::ExistingFile)
        ->needs(manifest);
    command
        ->add_option("--scene", options->scene_dir,
                     "Scene folder holding scene.yaml (its manifest and scenario)")
        ->excludes(manifest);
    command
        ->add_option("--out", options->out,
                     "Output folder (created if missing; only the files named above are "
                     "replaced)")
        ->required();
    command->callback([options] { run(*options); });
}

const bool registered = register_generate_command(30, setup);

}  // namespace
}  // namespace deltaseek::cli
