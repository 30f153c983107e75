// The command-line program's progress line and text helpers (header-only in tools/).
#include "progress.h"

#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "text_output.h"

namespace deltaseek::cli {
namespace {

TEST(CliProgress, ShownOnlyOnATerminalWithoutQuiet) {
    EXPECT_TRUE(progress_wanted(false, true));
    EXPECT_FALSE(progress_wanted(true, true));
    EXPECT_FALSE(progress_wanted(false, false));
    EXPECT_FALSE(progress_wanted(true, false));
}

TEST(CliProgress, ProgressOptionForcesOrSilencesIt) {
    // --progress always: also without a terminal (a batch log); never: as --quiet.
    EXPECT_TRUE(progress_wanted(false, false, ProgressMode::kAlways));
    EXPECT_TRUE(progress_wanted(false, true, ProgressMode::kAlways));
    EXPECT_FALSE(progress_wanted(true, false, ProgressMode::kAlways));
    EXPECT_FALSE(progress_wanted(false, true, ProgressMode::kNever));
    EXPECT_TRUE(progress_wanted(false, true, ProgressMode::kAuto));
    EXPECT_FALSE(progress_wanted(false, false, ProgressMode::kAuto));
}

// What a ProgressLine writes to a stream, read back.
std::string written(std::FILE* stream) {
    std::fflush(stream);
    std::rewind(stream);
    std::string text;
    for (int c; (c = std::fgetc(stream)) != EOF;) text += static_cast<char>(c);
    return text;
}

TEST(CliProgress, NotOnATerminalLinesAreAppendedNotRewritten) {
    std::FILE* log = std::tmpfile();
    ASSERT_NE(log, nullptr);
    {
        ProgressLine line(true, false, log);
        line.note("study: occupancy grid", 0.0);
        line.start("sweep chassis poses");
        line.update(0, 1000);
        line.update(10, 1000);              // within 10 s of the last line: not written
        line.start("sweep chassis poses");  // the same work: nothing restarts
        line.update(500, 1000);
        line.update(1000, 1000);  // done is always written
        line.clear();
    }
    EXPECT_EQ(written(log),
              "study: occupancy grid (<1 s so far)\n"
              "sweep chassis poses: 0% (0 of 1000), estimating time left\n"
              "sweep chassis poses: 100% (1000 of 1000), done\n");
    std::fclose(log);
}

TEST(CliProgress, OnATerminalOneLineIsRedrawnAndErased) {
    std::FILE* tty = std::tmpfile();
    ASSERT_NE(tty, nullptr);
    {
        ProgressLine line(true, true, tty);
        line.start("paths");
        line.update(0, 4);
        line.update(4, 4);
    }
    EXPECT_EQ(written(tty),
              "\rpaths: 0% (0 of 4), estimating time left\033[K"
              "\rpaths: 100% (4 of 4), done\033[K\r\033[K");
    std::fclose(tty);
}

TEST(CliProgress, DurationsReadAsAPersonWouldSayThem) {
    EXPECT_EQ(format_duration(0.2), "<1 s");
    EXPECT_EQ(format_duration(std::nan("")), "<1 s");
    EXPECT_EQ(format_duration(1.0), "1 s");
    EXPECT_EQ(format_duration(41.2), "42 s");  // rounded up: never promise too little
    EXPECT_EQ(format_duration(61.0), "1 min 01 s");
    EXPECT_EQ(format_duration(3599.0), "59 min 59 s");
    EXPECT_EQ(format_duration(2 * 3600.0 + 7 * 60.0 + 5.0), "2 h 07 min");
}

TEST(CliProgress, LineHasPercentCountAndEstimate) {
    EXPECT_EQ(format_progress("sweep wrist poses", 0, 1200, 0.0),
              "sweep wrist poses: 0% (0 of 1200), estimating time left");
    // Half done in 10 s: about 10 s left.
    EXPECT_EQ(format_progress("sweep wrist poses", 600, 1200, 10.0),
              "sweep wrist poses: 50% (600 of 1200), about 10 s left");
    // A third done in 100 s: 200 s left.
    EXPECT_EQ(format_progress("paths", 1, 3, 100.0),
              "paths: 33% (1 of 3), about 3 min 20 s left");
    // Too early to tell: under 0.5 s, or under 1 % of the work.
    EXPECT_EQ(format_progress("paths", 2, 3, 0.1),
              "paths: 66% (2 of 3), estimating time left");
    EXPECT_EQ(format_progress("paths", 5, 1000, 60.0),
              "paths: 0% (5 of 1000), estimating time left");
    EXPECT_EQ(format_progress("paths", 1000, 1000, 60.0),
              "paths: 100% (1000 of 1000), done");
    // Out-of-range counts are clamped, an empty job is done.
    EXPECT_EQ(format_progress("paths", 5, 3, 1.0), "paths: 100% (3 of 3), done");
    EXPECT_EQ(format_progress("paths", 0, 0, 1.0), "paths: 100% (0 of 0), done");
}

TEST(CliText, NoNegativeZero) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%+.3f", clean_zero(-0.0, 3));
    EXPECT_STREQ(buffer, "+0.000");
    std::snprintf(buffer, sizeof buffer, "%.3f", clean_zero(-0.0004, 3));
    EXPECT_STREQ(buffer, "0.000");
    std::snprintf(buffer, sizeof buffer, "%.3f", clean_zero(-0.0006, 3));
    EXPECT_STREQ(buffer, "-0.001");
    std::snprintf(buffer, sizeof buffer, "%.4f", clean_zero(-0.00004, 4));
    EXPECT_STREQ(buffer, "0.0000");
    EXPECT_EQ(clean_zero(-1.5, 1), -1.5);
    EXPECT_EQ(clean_zero(0.0001, 3), 0.0001);
}

TEST(CliText, AppendfAppends) {
    std::string text = "a";
    appendf(text, " %d %s %.2f", 42, "b", 1.5);
    appendf(text, "%s", "");
    EXPECT_EQ(text, "a 42 b 1.50");
    std::string long_text;
    appendf(long_text, "%s", std::string(1000, 'x').c_str());
    EXPECT_EQ(long_text.size(), 1000u);
}

}  // namespace
}  // namespace deltaseek::cli
