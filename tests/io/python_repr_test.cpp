#include "io/python_repr.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace deltaseek {
namespace {

// Each expected string is what CPython 3.11 prints for repr(float(x)).
TEST(PythonRepr, MatchesCPython) {
    EXPECT_EQ(python_repr(1.0), "1.0");
    EXPECT_EQ(python_repr(0.0), "0.0");
    EXPECT_EQ(python_repr(-0.0), "-0.0");
    EXPECT_EQ(python_repr(0.1), "0.1");
    EXPECT_EQ(python_repr(-9.81), "-9.81");
    EXPECT_EQ(python_repr(0.840823), "0.840823");
    EXPECT_EQ(python_repr(1.0668 * 0.840823), "0.8969899764");
    EXPECT_EQ(python_repr(0.1 + 0.2), "0.30000000000000004");
    EXPECT_EQ(python_repr(123456.0), "123456.0");
    EXPECT_EQ(python_repr(1e15), "1000000000000000.0");
    EXPECT_EQ(python_repr(1e16), "1e+16");
    EXPECT_EQ(python_repr(1.5e16), "1.5e+16");
    EXPECT_EQ(python_repr(0.0001), "0.0001");
    EXPECT_EQ(python_repr(0.00001), "1e-05");
    EXPECT_EQ(python_repr(-1.25e-7), "-1.25e-07");
    EXPECT_EQ(python_repr(1e300), "1e+300");
    EXPECT_EQ(python_repr(5e-324), "5e-324");
    EXPECT_EQ(python_repr(std::numeric_limits<double>::infinity()), ".inf");
    EXPECT_EQ(python_repr(-std::numeric_limits<double>::infinity()), "-.inf");
    EXPECT_EQ(python_repr(std::nan("")), ".nan");
}

TEST(PythonRepr, ReadsBackExactly) {
    for (const double v : {0.1, 2.0 / 3.0, 1e-300, 12345.678901234567, -7.0e22}) {
        EXPECT_EQ(std::strtod(python_repr(v).c_str(), nullptr), v) << python_repr(v);
    }
}

// Each expected value is CPython's round(x, n).
TEST(PythonRound, MatchesCPython) {
    EXPECT_EQ(python_round(2.675, 2), 2.67);  // 2.675 is 2.67499999... in binary
    EXPECT_EQ(python_round(0.5, 0), 0.0);     // an exact tie goes to even
    EXPECT_EQ(python_round(1.5, 0), 2.0);
    EXPECT_EQ(python_round(0.1234565, 6), 0.123456);  // below the tie in binary
    EXPECT_EQ(python_round(-0.0000004, 6), -0.0);
    EXPECT_EQ(python_round(0.6056616, 3), 0.606);
    EXPECT_EQ(python_round(123.4567891234, 9), 123.456789123);
}

}  // namespace
}  // namespace deltaseek
