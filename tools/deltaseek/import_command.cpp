// deltaseek import: an IFC2X3 file -> a scene folder (manifest + meshes).
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <vector>

#include <deltaseek/deltaseek.h>
#include <deltaseek/ifc_import.h>
#include <deltaseek/manifest_writer.h>
#include <deltaseek/mesh_io.h>

#include "io/atomic_file.h"

#include "command_registry.h"
#include "option_checks.h"

namespace deltaseek::cli {
namespace {

namespace fs = std::filesystem;

struct ImportOptions {
    std::string ifc;
    std::string out;
    std::string geometry = "obb";
    std::vector<double> room;
    std::vector<double> z;
    std::string room_id = "room";
    std::string overlay;
    std::vector<std::string> exclude_classes;
    std::string manifest_name = "nominal.yaml";
    double min_cut_extent = kMinCutExtent;
    bool quiet = false;
};

void run(const ImportOptions& options) {
    IfcImportOptions settings;
    if (options.geometry == "obb")
        settings.geometry = IfcGeometry::kObb;
    else if (options.geometry == "aabb")
        settings.geometry = IfcGeometry::kAabb;
    else
        settings.geometry = IfcGeometry::kMesh;
    if (options.room.empty() != options.z.empty()) {
        throw InputError("--room", "--room X0 Y0 X1 Y1 and --z Z0 Z1 go together");
    }
    if (!options.room.empty()) {
        const std::vector<double>& r = options.room;
        if (!(r[0] < r[2]) || !(r[1] < r[3])) {
            throw InputError("--room", "needs X0 < X1 and Y0 < Y1");
        }
        if (!(options.z[0] < options.z[1])) throw InputError("--z", "needs Z0 < Z1");
        SceneRoom room;
        room.id = options.room_id;
        room.bounds = {r[0], r[1], r[2], r[3]};
        room.z_range = {options.z[0], options.z[1]};
        settings.room = room;
    }
    settings.min_cut_extent = options.min_cut_extent;
    settings.overlay = options.overlay;
    settings.exclude_classes = options.exclude_classes;
    if (!options.quiet) {
        settings.progress = [](const std::string& line) {
            std::cerr << "import: " << line << "\n";
        };
    }
    IfcImportResult result = import_ifc(options.ifc, settings);
    for (const std::string& warning : result.warnings) std::cerr << warning << "\n";

    // Only deltaseek's own files are written (the manifest and the meshes); anything
    // else in --out, and other files in its meshes/ folder, stay as they are.
    FileSet files;
    int meshes = 0;
    if (settings.geometry == IfcGeometry::kMesh) {
        for (std::size_t i = 0; i < result.meshes.size(); ++i) {
            const Element& e = result.scene.elements[i];
            if (e.geometry.type != GeometryType::kMesh) continue;
            files.emplace_back(e.geometry.mesh_file, ply_bytes(result.meshes[i]));
            ++meshes;
        }
    }
    files.emplace_back(options.manifest_name, manifest_yaml(result.scene));
    write_folder_atomically(options.out, files);
    if (!options.quiet) {
        const fs::path target(options.out);
        std::cerr << "import: wrote " << (target / options.manifest_name).string() << ": "
                  << result.scene.elements.size() << " elements";
        if (meshes)
            std::cerr << ", " << meshes << " meshes in " << (target / "meshes").string();
        std::cerr << "\n";
    }
}  // namespace

void setup(CLI::App& app) {
    auto options = std::make_shared<ImportOptions>();
    CLI::App* command = app.add_subcommand(
        "import",
        "Turn an IFC2X3 building model into a deltaseek scene: every product with a body "
        "becomes an element (id = GlobalId, IFC class, name), in metres with z up "
        "whatever "
        "the file's length unit. --geometry obb (default, paper mode) gives each product "
        "a box in its own placement frame; aabb a world-aligned box (for comparison: it "
        "inflates walls that are not on the world axes); mesh the product's triangles, "
        "with the openings assimp cuts, written as PLY files (world frame, metres) next "
        "to the manifest, each element still carrying its box. --room and --z cut the "
        "scene to one room; --overlay adds elements (fit-out units) from a YAML file "
        "holding `elements:` in the manifest's element schema. Writes DIR/nominal.yaml "
        "(and DIR/meshes/*.ply), each through a temporary file, and leaves every other "
        "file in DIR alone; a failure changes nothing. The STEP text is checked first "
        "(sections, parentheses, #references, "
        "unique ids and GlobalIds) and assimp reads it in a child process with a time "
        "and memory limit, so its crash is an error, not ours. Exit status 2 on bad "
        "input: not an IFC file, malformed STEP text, IFC4 or later (assimp reads "
        "IFC2X3 only), a truncated file, a file assimp crashes on, an empty room.\n"
        "Example (Hall B of the reference building):\n"
        "  deltaseek import --ifc ERS_B_STRUCT.ifc --out hall_b --room 2.7 -6.55 10.1 "
        "6.5 "
        "--z -0.2 2.55 --room-id hall_b --overlay scenes/overlays/hall_b_fitout.yaml");
    command->add_option("--ifc", options->ifc, "IFC2X3 file to read")->required();
    command
        ->add_option("--out", options->out,
                     "Output folder (created if missing; deltaseek's own files in it are "
                     "replaced, every other file is left alone)")
        ->required();
    command->add_option("--geometry", options->geometry, "obb (default), aabb or mesh")
        ->check(CLI::IsMember({"obb", "aabb", "mesh"}))
        ->capture_default_str();
    command
        ->add_option("--room", options->room,
                     "Clip to the room X0 Y0 X1 Y1 (metres, world frame); needs --z")
        ->expected(4)
        ->check(finite_in_range(-kCoordinateLimit, kCoordinateLimit));
    command
        ->add_option("--z", options->z, "Room height range Z0 Z1 (metres), with --room")
        ->expected(2)
        ->check(finite_in_range(-kCoordinateLimit, kCoordinateLimit));
    command->add_option("--room-id", options->room_id, "Room id written to source.room")
        ->capture_default_str();
    command
        ->add_option("--min-cut-extent", options->min_cut_extent,
                     "With --room: drop an element the room cuts to less than this "
                     "along a cut axis (metres; a sliver of the next room)")
        ->check(finite_in_range(0.0, 1.0))
        ->capture_default_str();
    command->add_option("--overlay", options->overlay,
                        "YAML file whose `elements:` are added after clipping");
    command->add_option("--exclude-class", options->exclude_classes,
                        "Leave out an IFC class (repeatable), e.g. IfcStairFlight");
    command->add_option("--name", options->manifest_name, "Manifest file name in --out")
        ->capture_default_str();
    command->add_flag("--quiet", options->quiet,
                      "No progress on stderr (warnings still)");
    command->callback([options] { run(*options); });
}

const bool registered = register_command(60, setup);

}  // namespace
}  // namespace deltaseek::cli
