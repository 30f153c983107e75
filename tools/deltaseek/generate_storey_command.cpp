// deltaseek generate storey: the synthetic corridor-and-rooms storey of
// reference-pipeline.md §5 as a scene folder (nominal.yaml and scene.yaml).
#include <algorithm>
#include <climits>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <string>

#include <deltaseek/manifest_writer.h>
#include <deltaseek/synthetic_storey.h>

#include "io/atomic_file.h"

#include "generate_command.h"
#include "option_checks.h"

namespace deltaseek::cli {
namespace {

namespace fs = std::filesystem;

struct StoreyCommandOptions {
    StoreyOptions storey;
    std::string out;
};

// A route budget for the whole storey: the reference's building-scale experiment
// plans 60 m routes (reference-pipeline.md §9).
constexpr double kStoreyBudget = 60.0;

// The scene folder's scene.yaml: no scenario (a sampled one is added with `generate
// scenario`), no robot (the shipped default), no room rectangle (every free grid
// position of the storey), the start in the corridor by its open west end.
std::string scene_yaml(const StoreyOptions& o) {
    const double span = o.rooms_per_side * o.room_width;
    const double start_x = std::min(1.0, span / 2.0);
    char text[1024];
    std::snprintf(
        text, sizeof text,
        "# Synthetic storey made by `deltaseek generate storey --seed %lld`\n"
        "# (reference-pipeline.md section 5; docs/generate.md). No scenario:\n"
        "# draw one with `deltaseek generate scenario --manifest nominal.yaml`\n"
        "# and name it here as `scenario: FILE`.\n"
        "schema_version: 1\n"
        "name: synthetic_storey_s%lld\n"
        "manifest: nominal.yaml\n"
        "study:\n"
        "  start: [%.3f, 0.0]   # in the corridor, by its open west end\n"
        "  budget: %.1f         # route budget, metres of drivable distance\n",
        o.seed, o.seed, start_x, kStoreyBudget);
    return text;
}

void run(const StoreyCommandOptions& options) {
    const Scene scene = generate_storey(options.storey);
    write_folder_atomically(options.out, {{"nominal.yaml", manifest_yaml(scene)},
                                          {"scene.yaml", scene_yaml(options.storey)}});
    std::map<std::string, int> counts;
    for (const Element& e : scene.elements) ++counts[e.ifc_class];
    const fs::path dir(options.out);
    std::printf("generate storey: wrote %s (%zu elements) and %s\n",
                (dir / "nominal.yaml").string().c_str(), scene.elements.size(),
                (dir / "scene.yaml").string().c_str());
    for (const auto& [ifc_class, count] : counts) {
        std::printf("  %-28s %d\n", ifc_class.c_str(), count);
    }
}

void setup(CLI::App& generate) {
    auto options = std::make_shared<StoreyCommandOptions>();
    StoreyOptions& s = options->storey;
    CLI::App* command = generate.add_subcommand(
        "storey",
        "The synthetic office storey of the reference pipeline (reference-pipeline.md "
        "section 5): a corridor with rooms down both sides, open at its west end; each "
        "room's corridor wall has a real door opening (jambs, and a lintel from 2.1 m), "
        "contents at varied heights drawn from the seed's stream, services overhead and "
        "columns along the corridor. 26 n + 6 elements for n rooms a side (110 by "
        "default). Writes DIR/nominal.yaml (the manifest) and DIR/scene.yaml (no "
        "scenario, no room rectangle, start by the corridor's west end), each through "
        "a temporary file; other files in DIR stay as they are. The same options give "
        "the same bytes.");
    command
        ->add_option("--seed", s.seed,
                     "Seed of the contents' random stream (a whole number >= 0)")
        ->required()
        ->transform(whole_in_range(0, LLONG_MAX));
    command->add_option("--world-name", s.world_name, "World name in the manifest")
        ->capture_default_str();
    command->add_option("--rooms-per-side", s.rooms_per_side, "Rooms on each side")
        ->capture_default_str()
        ->transform(whole_in_range(1, 1000));
    command->add_option("--room-width", s.room_width, "Room width along x, metres")
        ->capture_default_str()
        ->check(positive_in_range(0.01, 1000.0));
    command->add_option("--room-depth", s.room_depth, "Room depth across y, metres")
        ->capture_default_str()
        ->check(positive_in_range(0.01, 1000.0));
    command->add_option("--corridor-width", s.corridor_width, "Corridor width, metres")
        ->capture_default_str()
        ->check(positive_in_range(0.01, 1000.0));
    command
        ->add_option("--wall-height", s.wall_height,
                     "Wall height, metres (more than the 2.1 m door)")
        ->capture_default_str()
        ->check(positive_in_range(0.01, 1000.0));
    command->add_option("--wall-thickness", s.wall_thickness, "Wall thickness, metres")
        ->capture_default_str()
        ->check(positive_in_range(0.01, 1000.0));
    command
        ->add_option("--door-width", s.door_width,
                     "Door opening width, metres (less than the room width)")
        ->capture_default_str()
        ->check(positive_in_range(0.01, 1000.0));
    command
        ->add_option("--equipment-per-room", s.equipment_per_room,
                     "Floor-standing items in each room")
        ->capture_default_str()
        ->transform(whole_in_range(0, 100));
    command
        ->add_option("--out", options->out,
                     "Scene folder to write (created if missing; its parent must exist)")
        ->required();
    command->callback([options] { run(*options); });
}

const bool registered = register_generate_command(10, setup);

}  // namespace
}  // namespace deltaseek::cli
