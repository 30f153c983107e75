#include "io/pyyaml_scalar.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <regex>
#include <string_view>
#include <utility>

#include "io/python_repr.h"

namespace deltaseek {

std::string pyyaml_float(double value) {
    if (std::isnan(value)) return ".nan";
    if (std::isinf(value)) return value > 0 ? ".inf" : "-.inf";
    std::string text = python_repr(value);  // lower case already
    const std::size_t e = text.find('e');
    if (e != std::string::npos && text.find('.') == std::string::npos)
        text.insert(e, ".0");
    return text;
}

namespace {

// True when PyYAML's YAML 1.1 resolver would read the plain text as something other
// than a string (bool, int, float, null, timestamp, merge, value), so it must be
// quoted. The patterns are those of PyYAML's resolver.py.
bool resolves_to_non_string(const std::string& text) {
    static const std::regex kBool(
        "yes|Yes|YES|no|No|NO|true|True|TRUE|false|False|FALSE|on|On|ON|off|Off|OFF");
    static const std::regex kNull("~|null|Null|NULL");
    static const std::regex kFloat(
        "[-+]?(?:[0-9][0-9_]*)\\.[0-9_]*(?:[eE][-+][0-9]+)?"
        "|\\.[0-9][0-9_]*(?:[eE][-+][0-9]+)?"
        "|[-+]?[0-9][0-9_]*(?::[0-5]?[0-9])+\\.[0-9_]*"
        "|[-+]?\\.(?:inf|Inf|INF)"
        "|\\.(?:nan|NaN|NAN)");
    static const std::regex kInt(
        "[-+]?0b[0-1_]+"
        "|[-+]?0[0-7_]+"
        "|[-+]?(?:0|[1-9][0-9_]*)"
        "|[-+]?0x[0-9a-fA-F_]+"
        "|[-+]?[1-9][0-9_]*(?::[0-5]?[0-9])+");
    static const std::regex kTimestamp(
        "[0-9]{4}-[0-9]{2}-[0-9]{2}"
        "|[0-9]{4}-[0-9]{1,2}-[0-9]{1,2}(?:[Tt]|[ \\t]+)[0-9]{1,2}:[0-9]{2}:[0-9]{2}"
        "(?:\\.[0-9]*)?(?:[ \\t]*(?:Z|[-+][0-9]{1,2}(?::[0-9]{2})?))?");
    if (text == "<<" || text == "=") return true;
    // Only these first characters start a non-string plain scalar.
    const std::string_view starts = "-+.0123456789~yYnNtTfFoO";
    if (starts.find(text.front()) == std::string_view::npos) return false;
    // Past 5 characters (.inf, false) only ints, floats and timestamps are left, made
    // of digits, hex digits, signs, separators and a timestamp's T, Z and blanks.
    if (text.size() > 5 &&
        text.find_first_not_of("0123456789abcdefABCDEFxX_.:+-tTZ \t") !=
            std::string::npos)
        return false;
    return std::regex_match(text, kBool) || std::regex_match(text, kNull) ||
           std::regex_match(text, kFloat) || std::regex_match(text, kInt) ||
           std::regex_match(text, kTimestamp);
}

bool is_printable_ascii(const std::string& text) {
    for (const char c : text) {
        if (c < 0x20 || c > 0x7e) return false;  // char is signed: UTF-8 bytes < 0
    }
    return true;
}

// PyYAML's analyze_scalar for block context: may the text be written plain?
bool can_be_plain(const std::string& text) {
    if (text.empty() || text.front() == ' ' || text.back() == ' ') return false;
    if (text.rfind("---", 0) == 0 || text.rfind("...", 0) == 0) return false;
    const std::string_view indicators = "#,[]{}&*!|>'\"%@`";
    if (indicators.find(text.front()) != std::string_view::npos) return false;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        const bool followed_by_space = i + 1 == text.size() || text[i + 1] == ' ';
        if (i == 0 && (c == '?' || c == ':' || c == '-') && followed_by_space)
            return false;
        if (i > 0 && c == ':' && followed_by_space) return false;
        if (i > 0 && c == '#' && text[i - 1] == ' ') return false;
    }
    return !resolves_to_non_string(text);
}

// One code point of the UTF-8 text at `i` (advancing `i`). A byte that starts no
// well-formed sequence is taken as the code point of its value (U+0080..U+00FF).
std::uint32_t next_code_point(const std::string& text, std::size_t& i) {
    const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
    const unsigned char lead = byte(i);
    const int extra = lead >= 0xf0 && lead < 0xf8   ? 3
                      : lead >= 0xe0 && lead < 0xf0 ? 2
                      : lead >= 0xc0 && lead < 0xe0 ? 1
                                                    : 0;
    if (extra == 0 || i + static_cast<std::size_t>(extra) >= text.size()) {
        ++i;
        return lead;
    }
    std::uint32_t value = lead & (0x3fU >> extra);
    for (int k = 1; k <= extra; ++k) {
        const unsigned char next = byte(i + static_cast<std::size_t>(k));
        if ((next & 0xc0) != 0x80) {
            ++i;
            return lead;
        }
        value = (value << 6) | (next & 0x3fU);
    }
    i += static_cast<std::size_t>(extra) + 1;
    return value;
}

// PyYAML's named escapes (emitter.py ESCAPE_REPLACEMENTS); nullptr for the rest.
const char* named_escape(std::uint32_t c) {
    static constexpr std::pair<std::uint32_t, const char*> kNamed[] = {
        {0x00, "0"},  {0x07, "a"}, {0x08, "b"}, {0x09, "t"},   {0x0a, "n"},
        {0x0b, "v"},  {0x0c, "f"}, {0x0d, "r"}, {0x1b, "e"},   {'"', "\""},
        {'\\', "\\"}, {0x85, "N"}, {0xa0, "_"}, {0x2028, "L"}, {0x2029, "P"}};
    for (const auto& [code, name] : kNamed) {
        if (code == c) return name;
    }
    return nullptr;
}

// A double-quoted scalar as PyYAML writes one without allow_unicode: printable
// ASCII as is, the named escapes, then \xXX, \uXXXX or \UXXXXXXXX.
std::string double_quoted(const std::string& text) {
    std::string out = "\"";
    for (std::size_t i = 0; i < text.size();) {
        const std::uint32_t c = next_code_point(text, i);
        if (const char* name = named_escape(c)) {
            out += '\\';
            out += name;
        } else if (c >= 0x20 && c <= 0x7e) {
            out += static_cast<char>(c);
        } else {
            char escape[16];
            const char* format = c <= 0xff     ? "\\x%02X"
                                 : c <= 0xffff ? "\\u%04X"
                                               : "\\U%08X";
            std::snprintf(escape, sizeof escape, format, static_cast<unsigned>(c));
            out += escape;
        }
    }
    return out + "\"";
}

}  // namespace

std::string pyyaml_string(const std::string& text) {
    if (!is_printable_ascii(text)) return double_quoted(text);
    if (can_be_plain(text)) return text;
    std::string out = "'";
    for (const char c : text) {
        if (c == '\'') out += '\'';
        out += c;
    }
    return out + "'";
}

bool pyyaml_reads_as_string(const std::string& text) {
    return !text.empty() && !resolves_to_non_string(text);
}

}  // namespace deltaseek
