#include "work_limits.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include <deltaseek/error.h>

#include "option_checks.h"

namespace deltaseek::cli {
namespace {

// A count from 1 to `most` (1e15 or 2e9), written as digits or as 5e7: CLI11 is handed
// the digits.
CLI::Validator whole_count(double most, const std::string& most_text) {
    return CLI::Validator(
        [most, most_text](std::string& text) -> std::string {
            const std::string message = "must be a whole number from 1 to " + most_text +
                                        " (digits or as 5e7), got " + quote_value(text);
            if (text.empty()) return message;
            char* end = nullptr;
            const double value = std::strtod(text.c_str(), &end);
            if (end == text.c_str() || *end != '\0') return message;
            if (!(value >= 1.0 && value <= most) || value != std::floor(value))
                return message;
            text = std::to_string(static_cast<long long>(value));
            return {};
        },
        "1 to " + most_text);
}

}  // namespace

void add_max_pairs_option(CLI::App& command, std::int64_t& max_pairs) {
    command
        .add_option(
            "--max-pairs", max_pairs,
            "Refuse at once (with the estimate) when the candidate positions make "
            "more pairs than this (at most 2e9); each pair holds 8 bytes and its "
            "share of a distance field (docs/limits.md)")
        ->capture_default_str()
        ->transform(whole_count(2e9, "2e9"));
}

void add_max_poses_option(CLI::App& command, std::int64_t& max_poses,
                          const std::string& when) {
    std::string help = when +
                       "refuse at once (with the estimate) when the candidate grid has "
                       "more base poses (positions x yaws) than this (docs/limits.md)";
    help[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(help[0])));
    command.add_option("--max-poses", max_poses, help)
        ->capture_default_str()
        ->transform(whole_count(1e15, "1e15"));
}

std::string count_text(double count) {
    if (count < 1e7 && count == std::floor(count)) {
        std::string digits = std::to_string(static_cast<long long>(count));
        for (int at = static_cast<int>(digits.size()) - 3; at > 0; at -= 3)
            digits.insert(static_cast<std::size_t>(at), ",");
        return digits;
    }
    return rate_text(count);
}

std::string rate_text(double value) {
    char text[48];
    std::snprintf(text, sizeof text, "%.2g", value);
    std::string s = text;
    if (const auto plus = s.find("e+"); plus != std::string::npos) {
        s.erase(plus + 1, 1);
        if (s[plus + 1] == '0') s.erase(plus + 1, 1);
    }
    return s;
}

std::string bytes_text(double bytes) {
    static const char* kUnits[] = {"bytes", "kB", "MB", "GB", "TB", "PB", "EB"};
    int unit = 0;
    while (bytes >= 1000.0 && unit < 6) bytes /= 1000.0, ++unit;
    char text[48];
    std::snprintf(text, sizeof text, bytes < 10.0 && unit > 0 ? "%.1f %s" : "%.0f %s",
                  bytes, kUnits[unit]);
    return text;
}

std::string hours_text(double seconds) {
    char text[48];
    if (seconds < 1.0) return "<1 s";
    if (seconds < 120.0) {
        std::snprintf(text, sizeof text, "~%.0f s", seconds);
    } else if (seconds < 7200.0) {
        std::snprintf(text, sizeof text, "~%.0f min", seconds / 60.0);
    } else {
        std::snprintf(text, sizeof text, "~%.2g h", seconds / 3600.0);
    }
    return text;
}

void require_pairs_within(const std::string& command, std::int64_t positions,
                          double grid_cells, std::int64_t max_pairs) {
    const double n = static_cast<double>(positions);
    const double pairs = n * (n - 1.0) / 2.0;
    if (!(pairs > static_cast<double>(max_pairs))) return;
    const double seconds = (n - 1.0) * grid_cells / kMeasuredFieldCellsPerSecond +
                           pairs / kMeasuredPairsPerSecond;
    throw InputError("deltaseek " + command,
                     count_text(n) + " positions make " + count_text(pairs) +
                         " pairs (about " + bytes_text(pairs * kBytesPerPair) +
                         " of ratios and " + count_text(n - 1.0) +
                         " distance fields of " + count_text(grid_cells) + " cells, " +
                         hours_text(seconds) + " at the measured " +
                         rate_text(kMeasuredPairsPerSecond) + " pairs/s and " +
                         rate_text(kMeasuredFieldCellsPerSecond) +
                         " field cells/s); over the limit of " +
                         count_text(static_cast<double>(max_pairs)) +
                         " pairs (--max-pairs raises it)");
}

void require_poses_within(const std::string& command, std::int64_t positions,
                          std::int64_t base_poses, std::int64_t max_poses,
                          const std::string& estimate) {
    if (base_poses <= max_poses) return;
    throw InputError("deltaseek " + command,
                     count_text(static_cast<double>(positions)) + " positions make " +
                         count_text(static_cast<double>(base_poses)) + " base poses (" +
                         estimate + "); over the limit of " +
                         count_text(static_cast<double>(max_poses)) +
                         " base poses (--max-poses raises it)");
}

}  // namespace deltaseek::cli
