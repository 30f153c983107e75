#include "deltaseek/study_report.h"

#include <string>

#include <gtest/gtest.h>

#include "deltaseek/reports.h"
#include "io/build_info.h"
#include "study/report_test_data.h"

namespace deltaseek {
namespace {

using test::count_of;

TEST(ReportHtml, SelfContainedPageWithInlineFigures) {
    const test::ReportInputs in = test::report_inputs();
    const std::string html = study_html(in.result, in.bundle, in.robot);
    EXPECT_EQ(html.rfind("<!DOCTYPE html>\n<html lang=\"en\">", 0), 0u);
    EXPECT_EQ(test::markup_error(html), "");
    EXPECT_NE(html.find("<title>deltaseek study: synthetic_hall</title>"),
              std::string::npos);
    EXPECT_NE(html.find("<h1>deltaseek study: synthetic_hall</h1>"), std::string::npos);
    // The four figures inline, nothing fetched, no script.
    EXPECT_EQ(count_of(html, "<svg xmlns="), 4);
    EXPECT_EQ(count_of(html, "<figure id=\"figure_"), 4);
    EXPECT_EQ(html.find("<img"), std::string::npos);
    EXPECT_EQ(html.find("<script"), std::string::npos);
    EXPECT_EQ(html.find("src="), std::string::npos);
    EXPECT_EQ(html.find("href="), std::string::npos);
}

TEST(ReportHtml, SameContentAsTheMarkdown) {
    const test::ReportInputs in = test::report_inputs();
    const std::string html = study_html(in.result, in.bundle, in.robot);
    EXPECT_NE(html.find("<h2>Results</h2>"), std::string::npos);
    EXPECT_NE(html.find("<h3>chassis route</h3>"), std::string::npos);
    EXPECT_NE(html.find("<li><strong>chassis</strong> route: observed 2 of 4 changes"),
              std::string::npos);
    // Markdown escapes undone, HTML escapes applied.
    EXPECT_NE(
        html.find(
            "<li>I1-win&amp;shift: routing outcome — admissible from 2 of 8 chassis "
            "poses"),
        std::string::npos)
        << html;
    EXPECT_NE(html.find("<td>O1&lt;behind&gt;,rack</td>"), std::string::npos);
    EXPECT_EQ(html.find("O1<behind>"), std::string::npos);
    EXPECT_EQ(html.find("\\&"), std::string::npos);
    // One table per configuration plus capability, envelope and three route tables.
    EXPECT_EQ(count_of(html, "<table>"), 3 + 1 + 1 + 3);
    EXPECT_NE(html.find("<td class=\"num\">62.5 %</td>"), std::string::npos);
    // Nested list of misses under the configuration's item.
    EXPECT_NE(html.find("budget.\n<ul>\n<li>H1-tote: capability limit"),
              std::string::npos)
        << html.substr(html.find("<h2>Results</h2>"), 900);
}

TEST(ReportHtml, ByteIdenticalWhenCalledTwice) {
    const test::ReportInputs in = test::report_inputs();
    EXPECT_EQ(study_html(in.result, in.bundle, in.robot),
              study_html(in.result, in.bundle, in.robot));
}

// E7: every report folder's Markdown ends with the provenance (version, commit,
// command, input files with SHA-256 prefixes, options), and its index.html shows it.
TEST(ReportHtml, StudyFolderCarriesTheProvenanceBlock) {
    const test::ReportInputs in = test::report_inputs();
    Provenance provenance;
    provenance.command = "study";
    provenance.inputs.push_back(
        {"scenario", "hall|b/changes.yaml", std::string(64, 'f')});
    provenance.add_option("spacing", 1.0);
    provenance.add_option("room", std::vector<double>{0.0, 0.0, 4.0, 3.0});
    const FileSet files = study_files(provenance, in.result, in.bundle, in.robot);
    std::string md, html;
    for (const auto& [name, text] : files) {
        if (name == "study.md") md = text;
        if (name == "index.html") html = text;
    }
    const std::string block = provenance_markdown(provenance);
    ASSERT_FALSE(md.empty());
    EXPECT_EQ(md.substr(md.size() - block.size()), block);
    EXPECT_NE(block.find("- deltaseek " + build_info().version + ", commit "),
              std::string::npos);
    EXPECT_NE(block.find("- command: `deltaseek study`"), std::string::npos);
    EXPECT_NE(block.find("  - scenario: hall\\|b/changes.yaml (ffffffffffff)"),
              std::string::npos)
        << block;
    EXPECT_NE(block.find("- options: spacing 1, room 0 0 4 3"), std::string::npos)
        << block;
    EXPECT_EQ(test::markup_error(html), "");
    EXPECT_NE(html.find("<h2>Provenance</h2>"), std::string::npos);
    EXPECT_NE(html.find("hall|b/changes.yaml (ffffffffffff)"), std::string::npos);
    EXPECT_EQ(html, study_html(provenance, in.result, in.bundle, in.robot));
}

}  // namespace
}  // namespace deltaseek
