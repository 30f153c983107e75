// `deltaseek import` end to end: exit codes, files written, nothing half-written.
#include <filesystem>

#include <gtest/gtest.h>

#include "deltaseek/manifest.h"
#include "deltaseek/mesh_io.h"
#include "test_paths.h"

namespace deltaseek {
namespace {

namespace fs = std::filesystem;

std::string fixture(const std::string& name) {
    return test::source_dir() + "/scenes/fixtures/ifc/" + name;
}

fs::path fresh_dir(const std::string& name) {
    const fs::path dir =
        fs::path(test::write_temp_file("import_cli/" + name + ".keep", ""))
            .parent_path() /
        name;
    fs::remove_all(dir);
    return dir;
}

test::CommandResult import(const std::string& args) {
    return test::run_command(test::cli_path() + " import " + args);
}

TEST(ImportCommand, WritesAManifest) {
    const fs::path out = fresh_dir("wall");
    const auto r =
        import("--ifc " + fixture("wall_opening.ifc") + " --out " + out.string());
    ASSERT_EQ(r.status, 0) << r.err;
    const Scene scene = load_manifest((out / "nominal.yaml").string());
    ASSERT_EQ(scene.elements.size(), 1u);
    EXPECT_EQ(scene.elements[0].id, "2O2Fr$t4X7Zf8NOew3FLOH");
    EXPECT_NE(r.err.find("import: wrote"), std::string::npos);
    // Only the manifest and no temporary folder beside it.
    int entries = 0;
    for (const auto& e : fs::directory_iterator(out.parent_path())) {
        entries += e.path().filename().string().find(".import-") != std::string::npos;
    }
    EXPECT_EQ(entries, 0);
}

TEST(ImportCommand, MeshModeWritesPlyNextToTheManifest) {
    const fs::path out = fresh_dir("mesh");
    const auto r = import("--quiet --geometry mesh --ifc " + fixture("wall_opening.ifc") +
                          " --out " + out.string() + " --overlay " + test::source_dir() +
                          "/scenes/overlays/hall_b_fitout.yaml");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(r.err.empty()) << r.err;
    const Scene scene = load_manifest((out / "nominal.yaml").string());
    ASSERT_EQ(scene.elements.size(), 3u);
    const Element& wall = scene.elements[0];
    ASSERT_EQ(wall.geometry.type, GeometryType::kMesh);
    const TriangleMesh mesh = read_ply(wall.geometry.mesh_file);
    EXPECT_NEAR(mesh.area(), 19.04, 1e-4);
    EXPECT_EQ(scene.elements[1].geometry.type,
              GeometryType::kBox);  // the overlay's boxes
}

TEST(ImportCommand, BadInputExitsTwoAndWritesNothing) {
    const struct {
        std::string args, words;
    } cases[] = {
        {"--ifc " + fixture("not_ifc.ifc"), "not an IFC file"},
        {"--ifc " + fixture("ifc4.ifc"), "IFC2X3 only"},
        {"--ifc " + fixture("truncated.ifc"), "truncated"},
        {"--ifc " + fixture("wall_opening.ifc") + " --room 50 50 60 60 --z 0 3",
         "holds none"},
        {"--ifc " + fixture("wall_opening.ifc") + " --room 5 0 1 1 --z 0 3", "X0 < X1"},
        {"--ifc " + fixture("wall_opening.ifc") + " --room 0 0 1 1", "go together"},
        {"--ifc " + fixture("wall_opening.ifc") + " --geometry cones", "cones"},
    };
    for (const auto& c : cases) {
        const fs::path out = fresh_dir("bad");
        const auto r = import(c.args + " --out " + out.string());
        EXPECT_EQ(r.status, 2) << c.args << "\n" << r.err;
        EXPECT_NE(r.err.find(c.words), std::string::npos) << c.args << "\n" << r.err;
        EXPECT_FALSE(fs::exists(out)) << c.args;
    }
}

TEST(ImportCommand, DegenerateProductIsAWarning) {
    const fs::path out = fresh_dir("degenerate");
    const auto r = import("--quiet --ifc " + fixture("degenerate_product.ifc") +
                          " --out " + out.string());
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.err.find("warning: skipped IFCWALLSTANDARDCASE 1Bad$Wall_Degenerate01"),
              std::string::npos)
        << r.err;
    EXPECT_EQ(
        load_manifest((out / "nominal.yaml").string()).source.skipped_degenerate_products,
        1);
}

TEST(ImportCommand, HelpNamesEveryOption) {
    const auto r = test::run_command(test::cli_path() + " import --help");
    EXPECT_EQ(r.status, 0);
    for (const char* option :
         {"--ifc", "--out", "--geometry", "--room", "--z", "--overlay", "--exclude-class",
          "--min-cut-extent", "--quiet"}) {
        EXPECT_NE(r.out.find(option), std::string::npos) << option;
    }
}

}  // namespace
}  // namespace deltaseek
