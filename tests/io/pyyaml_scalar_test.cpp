#include "io/pyyaml_scalar.h"

#include <cmath>
#include <cstdlib>
#include <limits>
#include <random>
#include <string>

#include <gtest/gtest.h>

namespace deltaseek {
namespace {

// Each expected string is what PyYAML 6.0 prints for yaml.safe_dump(float(x)): repr,
// lower case, with ".0" before an exponent that has no dot before it.
TEST(PyYamlFloat, MatchesPyYamlSafeDump) {
    EXPECT_EQ(pyyaml_float(4e-06), "4.0e-06");  // repr 4e-06: PyYAML reads a string
    EXPECT_EQ(pyyaml_float(1e16), "1.0e+16");   // repr 1e+16
    EXPECT_EQ(pyyaml_float(1e-07), "1.0e-07");
    EXPECT_EQ(pyyaml_float(-2e-06), "-2.0e-06");
    EXPECT_EQ(pyyaml_float(5e-324), "5.0e-324");
    EXPECT_EQ(pyyaml_float(123456789012345680.0), "1.2345678901234568e+17");  // has a dot
    EXPECT_EQ(pyyaml_float(-1.5e-300), "-1.5e-300");
    EXPECT_EQ(pyyaml_float(0.1), "0.1");
    EXPECT_EQ(pyyaml_float(1.0), "1.0");  // integral: still a float
    EXPECT_EQ(pyyaml_float(0.0), "0.0");
    EXPECT_EQ(pyyaml_float(-0.0), "-0.0");
    EXPECT_EQ(pyyaml_float(0.0001), "0.0001");  // the last exponent in fixed notation
    EXPECT_EQ(pyyaml_float(1e15), "1000000000000000.0");
    EXPECT_EQ(pyyaml_float(std::numeric_limits<double>::infinity()), ".inf");
    EXPECT_EQ(pyyaml_float(-std::numeric_limits<double>::infinity()), "-.inf");
    EXPECT_EQ(pyyaml_float(std::nan("")), ".nan");
    EXPECT_EQ(pyyaml_float(-std::nan("")), ".nan");
}

// Seeded doubles of every size: the text has a dot or is .inf/.nan (YAML 1.1's float
// needs one) and reads back to the same double.
TEST(PyYamlFloat, HasADotAndReadsBackExactly) {
    std::mt19937_64 rng(19);
    std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
    std::uniform_int_distribution<int> exponent(-1074, 1023);  // binary: all of double
    for (int i = 0; i < 20000; ++i) {
        const double v = std::ldexp(mantissa(rng), exponent(rng));
        // ...and short decimals from 1e-20 to 1e15, as a scenario's round(x, 6) gives.
        const double x = i % 2 == 0 ? v
                                    : std::round(mantissa(rng) * 1e6) *
                                          std::pow(10.0, (i / 2) % 30 - 26);
        const std::string text = pyyaml_float(x);
        EXPECT_NE(text.find('.'), std::string::npos) << text;
        EXPECT_EQ(std::strtod(text.c_str(), nullptr), x) << text;
    }
}

// pyyaml_string's layout is checked through the scenario writer
// (ScenarioWriter.StringsAreQuotedAsPyYamlQuotesThem); here what PyYAML's resolver
// reads as a string: python3 -c "import yaml; print(type(yaml.safe_load(S)))".
TEST(PyYamlString, WhatPyYamlReadsAsAString) {
    for (const char* text : {"plain text", "1e5", "-a", "0o17", "_1", "it's", "wall_01",
                             "Basic Wall:Generic - 8\":294750", "?x"}) {
        EXPECT_TRUE(pyyaml_reads_as_string(text)) << text;
    }
    for (const char* text :
         {"",     "123",   "-0",   "1.5",        ".5", "4.0e-06", "1_000",
          "0x1F", "0b101", "1:20", "yes",        "On", "true",    "null",
          "~",    ".inf",  ".nan", "2001-12-14", "<<", "="}) {
        EXPECT_FALSE(pyyaml_reads_as_string(text)) << text;
    }
    EXPECT_EQ(pyyaml_string("1.5"), "'1.5'");
    EXPECT_EQ(pyyaml_string("1e5"), "1e5");
    EXPECT_EQ(pyyaml_string("yes"), "'yes'");
}

}  // namespace
}  // namespace deltaseek
