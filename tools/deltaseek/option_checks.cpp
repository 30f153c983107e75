#include "option_checks.h"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>

#include <deltaseek/error.h>

namespace deltaseek::cli {
namespace {

std::string got(const std::string& text) { return ", got " + quote_value(text); }

// The whole text as a double (strtod: "nan", "inf" and overflow to inf included).
std::optional<double> parse_number(const std::string& text) {
    if (text.empty()) return std::nullopt;
    char* end = nullptr;
    const double value = std::strtod(text.c_str(), &end);
    if (end == text.c_str() || *end != '\0') return std::nullopt;
    return value;
}

}  // namespace

std::string readable_number(double value) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.6g", value);
    return buffer;
}

CLI::Validator finite_in_range(double lo, double hi) {
    const std::string range = readable_number(lo) + " to " + readable_number(hi);
    return CLI::Validator(
        [lo, hi](std::string& text) -> std::string {
            const std::optional<double> value = parse_number(text);
            if (!value) return "must be a number" + got(text);
            if (!std::isfinite(*value)) return "must be a finite number" + got(text);
            if (*value < lo || *value > hi) {
                return "must be between " + readable_number(lo) + " and " +
                       readable_number(hi) + got(text);
            }
            return {};
        },
        range);
}

CLI::Validator positive_in_range(double min, double max) {
    const std::string range = readable_number(min) + " to " + readable_number(max);
    return CLI::Validator(
        [min, max](std::string& text) -> std::string {
            const std::optional<double> value = parse_number(text);
            if (!value) return "must be a number" + got(text);
            if (!std::isfinite(*value) || !(*value > 0.0)) {
                return "must be a positive finite number" + got(text);
            }
            if (*value < min)
                return "must be at least " + readable_number(min) + got(text);
            if (*value > max)
                return "must be at most " + readable_number(max) + got(text);
            return {};
        },
        range);
}

CLI::Validator whole_in_range(long long lo, long long hi) {
    const std::string range = std::to_string(lo) + " to " + std::to_string(hi);
    return CLI::Validator(
        [lo, hi](std::string& text) -> std::string {
            const std::string message = "must be a whole number from " +
                                        std::to_string(lo) + " to " + std::to_string(hi) +
                                        got(text);
            if (text.empty()) return message;
            char* end = nullptr;
            errno = 0;
            const long long value = std::strtoll(text.c_str(), &end, 10);
            if (end == text.c_str() || *end != '\0' || errno == ERANGE) return message;
            if (value < lo || value > hi) return message;
            // CLI11 then converts the text with base detection, so "010" would be 8:
            // hand it the decimal value it was checked as.
            text = std::to_string(value);
            return {};
        },
        range);
}

Share shard_named(const std::string& text) {
    const auto fail = [&text]() -> Share {
        throw InputError("--shard",
                         "must be K/N with 1 <= K <= N <= " + std::to_string(kMaxShards) +
                             ", got " + quote_value(text));
    };
    const std::size_t slash = text.find('/');
    if (slash == std::string::npos) return fail();
    const auto whole = [&](std::size_t begin, std::size_t end, int& value) {
        const char* first = text.data() + begin;
        const char* last = text.data() + end;
        const auto [ptr, error] = std::from_chars(first, last, value);
        return first != last && error == std::errc() && ptr == last;
    };
    int k = 0, n = 0;
    if (!whole(0, slash, k) || !whole(slash + 1, text.size(), n)) return fail();
    if (n < 1 || n > kMaxShards || k < 1 || k > n) return fail();
    return {k - 1, n};
}

}  // namespace deltaseek::cli
