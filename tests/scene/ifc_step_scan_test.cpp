#include "scene/ifc_step_scan.h"

#include <filesystem>

#include <gtest/gtest.h>

#include "deltaseek/error.h"
#include "test_paths.h"

namespace deltaseek {
namespace {

std::string fixture(const std::string& name) {
    return test::source_dir() + "/scenes/fixtures/ifc/" + name;
}

TEST(IfcStepScan, ReadsSchemaUnitAndProducts) {
    const IfcStepInfo info = scan_ifc_step(fixture("feet.ifc"));
    EXPECT_EQ(info.schema, "IFC2X3");
    EXPECT_EQ(info.length_unit, "FOOT");
    EXPECT_DOUBLE_EQ(info.metres_per_unit, 0.3048);
    EXPECT_TRUE(info.length_unit_declared);
    const auto slab = info.products.find("1s7WttW8LF3wo3GFHzG7VQ");
    ASSERT_NE(slab, info.products.end());
    EXPECT_EQ(slab->second.step_class, "IFCSLAB");
    EXPECT_TRUE(slab->second.has_body);
    EXPECT_GT(slab->second.line, 0);
}

TEST(IfcStepScan, SiPrefix) {
    const IfcStepInfo info = scan_ifc_step(fixture("millimetres.ifc"));
    EXPECT_EQ(info.length_unit, "MILLIMETRE");
    EXPECT_DOUBLE_EQ(info.metres_per_unit, 0.001);
    EXPECT_DOUBLE_EQ(scan_ifc_step(fixture("wall_opening.ifc")).metres_per_unit, 1.0);
}

TEST(IfcStepScan, DecodesStrings) {
    EXPECT_EQ(decode_step_string("'it''s'"), "it's");
    EXPECT_EQ(decode_step_string("'8\\X\\22 wall'"), "8\" wall");
    EXPECT_EQ(decode_step_string("'\\X2\\00E9\\X0\\t\\X2\\00E9\\X0\\'"),
              "\xC3\xA9t\xC3\xA9");
    EXPECT_EQ(decode_step_string("'\\S\\i'"), "\xC3\xA9");  // 'i' + 128 = U+00E9
    EXPECT_EQ(decode_step_string("$"), "");
}

TEST(IfcStepScan, Errors) {
    const auto message = [](const std::string& path) -> std::string {
        try {
            scan_ifc_step(path);
        } catch (const InputError& e) {
            EXPECT_EQ(e.file(), path);
            return e.what();
        }
        return "";
    };
    EXPECT_NE(message(fixture("not_ifc.ifc")).find("not an IFC file"), std::string::npos);
    EXPECT_NE(message(fixture("ifc4.ifc")).find("IFC2X3 only"), std::string::npos);
    EXPECT_NE(message(fixture("truncated.ifc")).find("truncated"), std::string::npos);
    const std::string cut_after_statement = test::write_temp_file(
        "ifc/cut.ifc",
        "ISO-10303-21;\nHEADER;\nFILE_SCHEMA(('IFC2X3'));\nENDSEC;\nDATA;\n"
        "#1=IFCSIUNIT(*,.LENGTHUNIT.,$,.METRE.);\n");
    EXPECT_NE(message(cut_after_statement).find("truncated"), std::string::npos);
    const std::string open_string = test::write_temp_file(
        "ifc/open_string.ifc",
        "ISO-10303-21;\nHEADER;\nFILE_SCHEMA(('IFC2X3'));\nENDSEC;\nDATA;\n"
        "#1=IFCWALL('abc,\n");
    const std::string m = message(open_string);
    EXPECT_NE(m.find("string never closed"), std::string::npos) << m;
    EXPECT_NE(m.find(":6:"), std::string::npos) << m;
}

TEST(IfcStepScan, ReferenceBuilding) {
    const std::string path = test::shared_reference_dir() + "/ERS_B_STRUCT.ifc";
    if (!std::filesystem::exists(path))
        GTEST_SKIP() << "reference IFC " << path << " not found";
    const IfcStepInfo info = scan_ifc_step(path);
    EXPECT_EQ(info.length_unit, "FOOT");
    EXPECT_NEAR(info.metres_per_unit, 0.3048, 1e-15);
    EXPECT_EQ(info.products.at("0KvanlNQrCphrCb4tAxkG7").name,
              "Basic Wall:Interior - 4 7/8\" Partition (1-hr):296846");
}

}  // namespace
}  // namespace deltaseek
