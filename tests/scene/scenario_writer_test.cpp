// scenario_yaml: the reference layout (PyYAML's safe_dump), and every value back
// through load_scenario.
#include "deltaseek/scenario_writer.h"

#include <filesystem>

#include <gtest/gtest.h>

#include "deltaseek/error.h"
#include "deltaseek/scenario.h"
#include "test_elements.h"
#include "test_paths.h"

namespace deltaseek {
namespace {

Scene nominal() {
    Scene scene;
    scene.elements = {test::box_element("wall", {0, 0, 1}, {4, 0.2, 2}),
                      test::box_element("column", {2, 2, 1.5}, {0.4, 0.4, 3}),
                      test::box_element("duct", {1, -2, 2.5}, {3, 0.5, 0.3}),
                      test::box_element("beam", {-1, 1, 2.8}, {5, 0.3, 0.4})};
    return scene;
}

Element unexpected(const std::string& id, GeometryType type) {
    Element e = test::box_element(id, {3.25, -3.0, 0.4}, {0.8, 0.8, 0.8}, 0.125);
    e.ifc_class = "IfcBuildingElementProxy";
    e.name = "Crate: 'blue' #2";
    e.geometry.type = type;
    e.geometry.radius = 0.3;
    e.geometry.length = 1.2;
    e.rgba = {0.55, 0.28, 0.08, 1.0};
    e.is_static = false;
    e.collision = false;
    return e;
}

Scenario every_kind() {
    Scenario s;
    s.id = "every_kind";
    s.seed = 2147483647;
    s.description = "Hand-made: one of each, with awkward text.";
    Change c;
    c.id = "d1";
    c.type = ChangeType::kDisplaced;
    c.target = "wall";
    c.severity = 0.1 + 0.2;  // 0.30000000000000004
    c.translation = {0.389377, -1e-7, 0.0};
    s.changes.push_back(c);
    c = Change{};
    c.id = "r1";
    c.type = ChangeType::kRotated;
    c.target = "column";
    c.severity = 1.0;
    c.observability_class = "height";
    c.rotation = {0.004532, -0.01323, -0.428708};
    s.changes.push_back(c);
    c = Change{};
    c.id = "s1";
    c.type = ChangeType::kResized;
    c.target = "duct";
    c.scale_factors = {1.0, 0.78502, 1.0};
    s.changes.push_back(c);
    c = Change{};
    c.id = "true";  // a string PyYAML would read as a bool unquoted
    c.type = ChangeType::kMissing;
    c.target = "beam";
    c.severity = 0.5;
    s.changes.push_back(c);
    for (const auto& [id, type] : {std::pair{"cyl", GeometryType::kCylinder},
                                   std::pair{"ball", GeometryType::kSphere},
                                   std::pair{"123", GeometryType::kBox}}) {
        c = Change{};
        c.id = std::string("u-") + id;
        c.type = ChangeType::kUnexpected;
        c.severity = 0.25;
        c.element = unexpected(id, type);
        c.target = id;
        s.changes.push_back(c);
    }
    return s;
}

TEST(ScenarioWriter, EveryValueReadsBack) {
    const Scenario written = every_kind();
    const std::string path =
        test::write_temp_file("scenario_writer/every_kind.yaml", scenario_yaml(written));
    const Scene scene = nominal();
    const Scenario read = load_scenario(path, scene);
    EXPECT_EQ(read.id, written.id);
    EXPECT_EQ(read.seed, written.seed);
    EXPECT_EQ(read.description, written.description);
    EXPECT_FALSE(read.density.has_value());
    EXPECT_FALSE(read.unexpected_rate.has_value());
    ASSERT_EQ(read.changes.size(), written.changes.size());
    for (std::size_t i = 0; i < read.changes.size(); ++i) {
        const Change& a = read.changes[i];
        const Change& b = written.changes[i];
        SCOPED_TRACE(b.id);
        EXPECT_EQ(a.id, b.id);
        EXPECT_EQ(a.type, b.type);
        EXPECT_EQ(a.target, b.target);
        EXPECT_EQ(a.severity, b.severity);  // exact: python_repr round-trips
        EXPECT_EQ(a.observability_class, b.observability_class);
        EXPECT_EQ(a.translation, b.translation);
        EXPECT_EQ(a.rotation, b.rotation);
        EXPECT_EQ(a.scale_factors, b.scale_factors);
        ASSERT_EQ(a.element.has_value(), b.element.has_value());
        if (!b.element) continue;
        EXPECT_EQ(a.element->id, b.element->id);
        EXPECT_EQ(a.element->name, b.element->name);
        EXPECT_EQ(a.element->ifc_class, b.element->ifc_class);
        EXPECT_EQ(a.element->pose.xyz, b.element->pose.xyz);
        EXPECT_EQ(a.element->pose.rpy, b.element->pose.rpy);
        EXPECT_EQ(a.element->geometry.type, b.element->geometry.type);
        EXPECT_EQ(a.element->box_size(), b.element->box_size());
        EXPECT_EQ(a.element->rgba, b.element->rgba);
        EXPECT_EQ(a.element->is_static, b.element->is_static);
        EXPECT_EQ(a.element->collision, b.element->collision);
    }
}

TEST(ScenarioWriter, ReferenceLayoutAndKeyOrder) {
    Scenario s;
    s.id = "sampled";
    s.seed = 1;
    s.description = "Sampled at density 0.2 with seed 1.";
    s.density = 0.2;
    s.unexpected_rate = 0.05;
    Change c;
    c.id = "resized-001";
    c.type = ChangeType::kResized;
    c.target = "05LeiFLbH7dBxLmOb3F9k5";
    c.severity = 0.876;
    c.scale_factors = {0.840823, 1.0, 1.0};
    s.changes.push_back(c);
    c = Change{};
    c.id = "unexpected-000";
    c.type = ChangeType::kUnexpected;
    c.severity = 0.326;
    c.element = test::box_element("unexpected-000", {11.062245, 10.596193, 0.368},
                                  {0.736, 0.736, 0.736}, 1.559781);
    c.element->ifc_class = "IfcBuildingElementProxy";
    c.element->name = "Unexpected site object 000";
    c.element->rgba = {0.55, 0.28, 0.08, 1.0};
    c.target = "unexpected-000";
    s.changes.push_back(c);
    EXPECT_EQ(scenario_yaml(s), R"(schema_version: 1
scenario:
  id: sampled
  seed: 1
  description: Sampled at density 0.2 with seed 1.
  density: 0.2
  unexpected_rate: 0.05
deviations:
- id: resized-001
  type: resized
  target: 05LeiFLbH7dBxLmOb3F9k5
  severity: 0.876
  scale_factors:
  - 0.840823
  - 1.0
  - 1.0
- id: unexpected-000
  type: unexpected
  severity: 0.326
  element:
    id: unexpected-000
    ifc_class: IfcBuildingElementProxy
    name: Unexpected site object 000
    pose:
      xyz:
      - 11.062245
      - 10.596193
      - 0.368
      rpy:
      - 0.0
      - 0.0
      - 1.559781
    geometry:
      type: box
      size:
      - 0.736
      - 0.736
      - 0.736
    material:
      rgba:
      - 0.55
      - 0.28
      - 0.08
      - 1.0
    static: true
    collision: true
)");
}

// A value with no dot in its repr gets ".0" before the exponent, as
//   python3 -c "import yaml; print(yaml.safe_dump([4e-06, -2e-06, 1e-07, -1e-05]))"
// prints it: PyYAML (YAML 1.1) reads a bare 4e-06 as the string '4e-06'. The
// rotation 4e-06 is that of `generate scenario` on storey 1, seed 6.
TEST(ScenarioWriter, NumbersAsPyYamlWritesThem) {
    Scenario s;
    s.id = "small";
    Change c;
    c.id = "r";
    c.type = ChangeType::kRotated;
    c.target = "wall";
    c.severity = 1.0;
    c.rotation = {4e-06, -2e-06, 0.0};
    s.changes.push_back(c);
    c.id = "d";
    c.type = ChangeType::kDisplaced;
    c.target = "column";
    c.translation = {1e-07, -1e-05, -0.0};
    s.changes.push_back(c);
    const std::string text = scenario_yaml(s);
    EXPECT_NE(
        text.find("  severity: 1.0\n  rotation:\n  - 4.0e-06\n  - -2.0e-06\n  - 0.0\n"),
        std::string::npos)
        << text;
    EXPECT_NE(text.find("  translation:\n  - 1.0e-07\n  - -1.0e-05\n  - -0.0\n"),
              std::string::npos)
        << text;
    const std::string path = test::write_temp_file("scenario_writer/small.yaml", text);
    const Scenario read = load_scenario(path, nominal());
    ASSERT_EQ(read.changes.size(), 2u);
    EXPECT_EQ(read.changes[0].rotation, s.changes[0].rotation);
    EXPECT_EQ(read.changes[1].translation, s.changes[1].translation);
}

TEST(ScenarioWriter, NoDeviationsIsAnEmptyFlowList) {
    Scenario s;
    s.id = "none";
    const std::string text = scenario_yaml(s);
    EXPECT_EQ(text,
              "schema_version: 1\nscenario:\n  id: none\n  seed: 0\n  description: "
              "''\ndeviations: []\n");
    const std::string path = test::write_temp_file("scenario_writer/none.yaml", text);
    EXPECT_TRUE(load_scenario(path, nominal()).changes.empty());
}

// Each expected line was printed by
//   python3 -c "import yaml; print(yaml.safe_dump({'description': S}, sort_keys=False))"
// (PyYAML 6.0.3), and each text reads back as itself.
TEST(ScenarioWriter, StringsAreQuotedAsPyYamlQuotesThem) {
    const std::pair<std::string, std::string> cases[] = {
        {"plain text", "plain text"},
        {"123", "'123'"},
        {"true", "'true'"},
        {"a: b", "'a: b'"},
        {"#x", "'#x'"},
        {"x #y", "'x #y'"},
        {"-a", "-a"},
        {"- a", "'- a'"},
        {"1e5", "1e5"},
        {"1.5", "'1.5'"},
        {"0x1F", "'0x1F'"},
        {"2001-12-14", "'2001-12-14'"},
        {"~", "'~'"},
        {"", "''"},
        {"null", "'null'"},
        {" a", "' a'"},
        {"a ", "'a '"},
        {"yes", "'yes'"},
        {"On", "'On'"},
        {"<<", "'<<'"},
        {"=", "'='"},
        {"?x", "?x"},
        {"? x", "'? x'"},
        {"a:", "'a:'"},
        {"1:20", "'1:20'"},
        {".inf", "'.inf'"},
        {"it's", "it's"},
        {"\"q", "'\"q'"},
        {"Door-Double-Flush_Panel:72\" x 78\":306451",
         "Door-Double-Flush_Panel:72\" x 78\":306451"},
        {"0fZ$MiOnzIshQgTqMC2x8T", "0fZ$MiOnzIshQgTqMC2x8T"},
        {"---x", "'---x'"},
        {"@a", "'@a'"},
        {"a,b", "a,b"},
        {"[a]", "'[a]'"},
        {"tab\there", "\"tab\\there\""},
        {"0o17", "0o17"},
        {"0b101", "'0b101'"},
        {"-0", "'-0'"},
        {".5", "'.5'"},
        {"_1", "_1"},
        {"1_000", "'1_000'"},
        {"Gr\xC3\xB6\xC3\x9F"
         "e",
         "\"Gr\\xF6\\xDFe\""},
        {"\xE2\x82\xAC"
         "5",
         "\"\\u20AC5\""},
        {"\xF0\x9F\x98\x80", "\"\\U0001F600\""},
        {"back\\slash", "back\\slash"},
    };
    for (const auto& [text, expected] : cases) {
        Scenario s;
        s.id = "quoting";
        s.description = text;
        const std::string yaml = scenario_yaml(s);
        EXPECT_NE(yaml.find("\n  description: " + expected + "\n"), std::string::npos)
            << "[" << text << "]\n"
            << yaml;
        const std::string path =
            test::write_temp_file("scenario_writer/quoting.yaml", yaml);
        EXPECT_EQ(load_scenario(path, nominal()).description, text) << yaml;
    }
}

// PyYAML folds a line break into a quoted multi-line scalar; we escape it. Either
// reads back as the same text.
TEST(ScenarioWriter, LineBreaksAreEscaped) {
    Scenario s;
    s.id = "breaks";
    s.description = "line\nbreak";
    const std::string yaml = scenario_yaml(s);
    EXPECT_NE(yaml.find("  description: \"line\\nbreak\"\n"), std::string::npos) << yaml;
    const std::string path = test::write_temp_file("scenario_writer/breaks.yaml", yaml);
    EXPECT_EQ(load_scenario(path, nominal()).description, "line\nbreak");
}

TEST(ScenarioWriter, WriteIntoAMissingFolderFailsAndWritesNothing) {
    const std::filesystem::path folder =
        std::filesystem::path(test::write_temp_file("scenario_writer/x.txt", "x"))
            .parent_path() /
        "no_such_folder";
    EXPECT_THROW(write_scenario(every_kind(), (folder / "s.yaml").string()), InputError);
    EXPECT_FALSE(std::filesystem::exists(folder));
    const std::string path = (folder.parent_path() / "written.yaml").string();
    write_scenario(every_kind(), path);
    EXPECT_EQ(test::read_file(path), scenario_yaml(every_kind()));
}

}  // namespace
}  // namespace deltaseek
