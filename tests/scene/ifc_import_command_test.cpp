// `deltaseek import` end to end: exit codes, files written, nothing half-written.
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include <gtest/gtest.h>

#include "deltaseek/manifest.h"
#include "deltaseek/mesh_io.h"
#include "sanitizers.h"
#include "test_paths.h"

namespace deltaseek {
namespace {

namespace fs = std::filesystem;

using test::kAsan;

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

// Bytes of a file, and a file of bytes under the test temp folder.
std::string read_bytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

// Runs `import --quiet` on `ifc` and checks what every rejection must give: exit 2,
// exactly one line on stderr matching `line` (a regex), no --out folder.
void expect_rejected(const std::string& ifc, const std::string& line) {
    const fs::path out = fresh_dir("rejected");
    const auto r = import("--quiet --ifc " + ifc + " --out " + out.string());
    EXPECT_EQ(r.status, 2) << ifc << "\n" << r.err;
    EXPECT_TRUE(std::regex_match(r.err, std::regex(line + "\n"))) << r.err;
    EXPECT_FALSE(fs::exists(out)) << ifc;
}

std::string escaped(const std::string& path) {
    return std::regex_replace(path, std::regex(R"([.^$|()\[\]{}*+?\\])"), R"(\$&)");
}

// Found by flipping bytes of the fixtures against the CLI (seed 9, case 6 of
// random offset/value flips): wall_opening.ifc byte 1730, 'T' of IFCDIRECTION on
// line 34 -> 'P'. The STEP text is well-formed; assimp dies with SIGSEGV on the
// unknown entity, which used to kill deltaseek with no message.
TEST(ImportCommand, AssimpCrashIsExitTwo) {
    std::string bytes = read_bytes(fixture("wall_opening.ifc"));
    ASSERT_GT(bytes.size(), 1730u);
    ASSERT_EQ(bytes.substr(1722, 12), "IFCDIRECTION");
    bytes[1730] = 'P';
    const std::string ifc = test::write_temp_file("import_cli/flip_1730.ifc", bytes);
    // Under AddressSanitizer the fault may be reported (exit 1) before the signal.
    expect_rejected(ifc, escaped(ifc) + ": assimp failed reading the file \\(" +
                             (kAsan ? std::string(".*") : std::string("signal 11")) +
                             "\\)");
}

TEST(ImportCommand, DeepNestingIsExitTwo) {
    std::string bytes = read_bytes(fixture("wall_opening.ifc"));
    const std::string point = "#20=IFCCARTESIANPOINT((0.,0.,0.));";
    ASSERT_NE(bytes.find(point), std::string::npos);
    bytes.replace(bytes.find(point), point.size(),
                  "#20=IFCCARTESIANPOINT(" + std::string(100000, '(') + "0." +
                      std::string(100000, ')') + ");");
    const std::string ifc = test::write_temp_file("import_cli/deep.ifc", bytes);
    expect_rejected(ifc, escaped(ifc) +
                             ":16: parentheses nested more than 64 deep \\(IFC nests a "
                             "few levels\\): not an IFC model");
}

TEST(ImportCommand, DanglingReferenceIsExitTwo) {
    std::string bytes = read_bytes(fixture("wall_opening.ifc"));
    const std::string placement = "#103=IFCLOCALPLACEMENT(#35,#102);";
    ASSERT_NE(bytes.find(placement), std::string::npos);
    bytes.replace(bytes.find(placement), placement.size(),
                  "#103=IFCLOCALPLACEMENT(#35,#1020);");
    const std::string ifc = test::write_temp_file("import_cli/dangling.ifc", bytes);
    expect_rejected(
        ifc, escaped(ifc) + ":36: #1020 refers to an entity the file does not define");
}

// The reference building cut after its first 16,000 lines, closed with
// "ENDSEC;\nEND-ISO-10303-21;\n": assimp died with SIGSEGV on it.
TEST(ImportCommand, TruncatedReferenceBuildingIsExitTwo) {
    const std::string ers = test::shared_reference_dir() + "/ERS_B_STRUCT.ifc";
    if (!fs::exists(ers)) GTEST_SKIP() << "reference IFC " << ers << " not found";
    const std::string bytes = read_bytes(ers);
    std::size_t cut = 0;
    for (int line = 0; line < 16000; ++line) cut = bytes.find('\n', cut) + 1;
    ASSERT_GT(cut, 0u);
    const std::string ifc = test::write_temp_file(
        "import_cli/ers_cut.ifc", bytes.substr(0, cut) + "ENDSEC;\nEND-ISO-10303-21;\n");
    expect_rejected(
        ifc,
        escaped(ifc) + ":[0-9]+: #[0-9]+ refers to an entity the file does not define");
}

TEST(ImportCommand, DuplicateGlobalIdIsExitTwo) {
    const std::string ifc = fixture("duplicate_globalid.ifc");
    expect_rejected(ifc, escaped(ifc) +
                             ":57: GlobalId '2O2Fr\\$t4X7Zf8NOew3FLOH' of this "
                             "IFCWALLSTANDARDCASE is already the GlobalId of the "
                             "IFCWALLSTANDARDCASE on line 43 \\(a GlobalId names one "
                             "product\\)");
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
