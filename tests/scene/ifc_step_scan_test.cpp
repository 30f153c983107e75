#include "scene/ifc_step_scan.h"

#include <filesystem>
#include <fstream>
#include <sstream>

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
    // A name stays one line of valid UTF-8: controls become spaces, a byte that
    // starts no UTF-8 sequence or a lone surrogate U+FFFD.
    EXPECT_EQ(decode_step_string("'a\\X\\0Ab'"), "a b");
    EXPECT_EQ(decode_step_string("'a\xFF"
                                 "b'"),
              "a\xEF\xBF\xBD"
              "b");
    EXPECT_EQ(decode_step_string("'\\X2\\D800\\X0\\'"), "\xEF\xBF\xBD");
    EXPECT_EQ(decode_step_string("'\xC3\xA9'"), "\xC3\xA9");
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

// The fixture wall_opening.ifc with `from` replaced by `to` (which must occur).
std::string mutated(const std::string& name, const std::string& from,
                    const std::string& to) {
    std::ifstream in(fixture("wall_opening.ifc"));
    std::stringstream text;
    text << in.rdbuf();
    std::string s = text.str();
    const std::size_t at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) s.replace(at, from.size(), to);
    return test::write_temp_file("ifc/" + name + ".ifc", s);
}

// The one-line message scan_ifc_step throws for `path`, without the "FILE:" part.
std::string scan_error(const std::string& path) {
    try {
        scan_ifc_step(path);
    } catch (const InputError& e) {
        EXPECT_EQ(e.file(), path);
        const std::string what = e.what();
        EXPECT_EQ(what.find('\n'), std::string::npos) << what;
        return what.substr(std::min(what.size(), path.size() + 1));
    }
    return "no error";
}

TEST(IfcStepScan, Parentheses) {
    const std::string point = "#20=IFCCARTESIANPOINT((0.,0.,0.));";
    // 100,000 levels crashed assimp's recursive parser; the scanner stops at 64.
    EXPECT_EQ(scan_error(mutated("deep", point,
                                 "#20=IFCCARTESIANPOINT(" + std::string(100000, '(') +
                                     "0." + std::string(100000, ')') + ");")),
              "16: parentheses nested more than 64 deep (IFC nests a few levels): not "
              "an IFC model");
    const std::string at_limit = "#20=IFCCARTESIANPOINT(" + std::string(63, '(') + "0." +
                                 std::string(63, ')') + ");";
    EXPECT_NO_THROW(scan_ifc_step(mutated("deep_ok", point, at_limit)));
    EXPECT_EQ(
        scan_error(mutated("extra_close", point, "#20=IFCCARTESIANPOINT((0.,0.)),0.));")),
        "16: ')' without a matching '('");
    EXPECT_EQ(
        scan_error(mutated("unclosed", point, "#20=IFCCARTESIANPOINT((0.,\n0.,0.);")),
        "16: '(' not closed before the ';' on line 17");
    // Inside a string a parenthesis is text.
    EXPECT_NO_THROW(
        scan_ifc_step(mutated("string_paren", "'Door opening'", "'Door (opening'")));
}

TEST(IfcStepScan, OnlyPrintableAsciiOutsideStrings) {
    // A flipped byte in `.LENGTHUNIT.` once dropped the unit: millimetres read as metres.
    EXPECT_EQ(scan_error(mutated("control_byte", ".LENGTHUNIT.", ".LENGTH\x15NIT.")),
              "13: byte 0x15 outside a string: not STEP text (printable ASCII)");
    EXPECT_EQ(scan_error(mutated("high_byte", "FILE_SCHEMA", "FILE_SCH\x99MA")),
              "5: byte 0x99 outside a string: not STEP text (printable ASCII)");
    // Inside a string, bytes are the string's business (decoded to UTF-8 later).
    EXPECT_NO_THROW(scan_ifc_step(mutated("string_byte", "'Site'", "'S\xC3\xAFte'")));
}

TEST(IfcStepScan, GlobalIdsAreIfcBase64) {
    // A flipped byte inside the GlobalId string once reached the manifest as an id
    // that is not UTF-8.
    EXPECT_EQ(scan_error(mutated("global_id", "'2O2Fr$t4X7Zf8NOew3FLOH'",
                                 "'2O2Fr$t4X7Zf8NOew3FL\x86H'")),
              "43: the GlobalId of this IFCWALLSTANDARDCASE is not 22 characters of 0-9, "
              "A-Z, a-z, _ and $");
}

TEST(IfcStepScan, References) {
    EXPECT_EQ(scan_error(mutated("dangling", "#103=IFCLOCALPLACEMENT(#35,#102);",
                                 "#103=IFCLOCALPLACEMENT(#35,\n#1020);")),
              "37: #1020 refers to an entity the file does not define");
    EXPECT_EQ(scan_error(mutated("twice", "#101=IFCDIRECTION", "#100=IFCDIRECTION")),
              "34: entity #100 is defined twice (first on line 33)");
    EXPECT_EQ(scan_error(mutated("bad_id", "#31=IFCLOCALPLACEMENT",
                                 "\x0f"
                                 "31=IFCLOCALPLACEMENT")),
              "23: byte 0x0F outside a string: not STEP text (printable ASCII)");
    EXPECT_EQ(
        scan_error(mutated("no_hash", "#31=IFCLOCALPLACEMENT", "31=IFCLOCALPLACEMENT")),
        "23: an entity instance '#id=NAME(...);' expected in the DATA section, got "
        "'31=IFCLOCALPLACEMENT($,#23)'");
    EXPECT_EQ(scan_error(mutated("bad_name", "IFCDIRECTION((1.0",
                                 "IFCDIR\xCB"
                                 "CTION((1.0")),
              "34: byte 0xCB outside a string: not STEP text (printable ASCII)");
    EXPECT_EQ(
        scan_error(mutated("bad_keyword", "IFCDIRECTION((1.0", "IFCDIR-CTION((1.0")),
        "34: an entity instance '#id=NAME(...);' expected in the DATA section, got "
        "'#101=IFCDIR-CTION((1.0,0.0,0.0))'");
    EXPECT_EQ(scan_error(mutated("hash", "(#35,#102)", "(#35,#)")),
              "36: '#' not followed by an entity number");
    EXPECT_EQ(scan_error(mutated("long_id", "(#35,#102)", "(#35,#1234567890123456789)")),
              "36: entity reference #1234567890123456789 has more than 18 digits");
    // A '#' in a string is text.
    EXPECT_NO_THROW(scan_ifc_step(mutated("string_hash", "'Door opening'", "'Door #7'")));
}

TEST(IfcStepScan, Sections) {
    EXPECT_EQ(
        scan_error(mutated("no_header", "HEADER;\n", "")),
        "2: HEADER; expected after ISO-10303-21;, got 'FILE_DESCRIPTION(('ViewDefinition "
        "[Coord...'");
    EXPECT_EQ(scan_error(mutated("header_open", "ENDSEC;\nDATA;", "DATA;")),
              "6: the header section is not closed with ENDSEC;");
    EXPECT_EQ(scan_error(mutated("no_data", "DATA;", "IFCWALL;")),
              "7: DATA; or END-ISO-10303-21; expected after ENDSEC;, got 'IFCWALL'");
    EXPECT_EQ(scan_error(mutated("after_end", "END-ISO-10303-21;",
                                 "END-ISO-10303-21;\n#1=IFCWALL();")),
              "59: text after END-ISO-10303-21;: '#1=IFCWALL()'");
    EXPECT_EQ(
        scan_error(test::write_temp_file("ifc/only_header.ifc",
                                         "ISO-10303-21;\nHEADER;\nFILE_SCHEMA(('IFC2X3'))"
                                         ";\nENDSEC;\nEND-ISO-10303-21;\n")),
        "5: the file has no DATA section");
}

TEST(IfcStepScan, DuplicateGlobalId) {
    // Before, import wrote a manifest naming two elements 2O2Fr$t4X7Zf8NOew3FLOH
    // that load_manifest then rejected.
    const std::string path = fixture("duplicate_globalid.ifc");
    EXPECT_EQ(scan_error(path),
              "57: GlobalId '2O2Fr$t4X7Zf8NOew3FLOH' of this IFCWALLSTANDARDCASE is "
              "already the GlobalId of the IFCWALLSTANDARDCASE on line 43 (a GlobalId "
              "names one product)");
}

TEST(IfcStepScan, ConversionUnitWithAnUntypedMeasure) {
    // IFCMEASUREWITHUNIT(0.3048,...) without IFCLENGTHMEASURE( ... ): the fuzzer found
    // the scanner reading the value from before the string's start (UBSan overflow).
    const std::string path = test::source_dir() +
                             "/tests/fuzz/regressions/step_scan/"
                             "conversion-unit-untyped-measure.ifc";
    EXPECT_EQ(scan_error(path),
              "9: length unit 'FOOT' has no positive conversion factor");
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
