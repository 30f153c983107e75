#pragma once

#include <cctype>
#include <cstdio>
#include <string>
#include <string_view>

namespace deltaseek::textfmt {

// `value` with exactly `digits` decimals in the "C" format; -0.00 prints as 0.00,
// which would read as a sign error in a table.
inline std::string fixed(double value, int digits) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.*f", digits, value);
    std::string out = buffer;
    if (out.find_first_not_of("-0.") == std::string::npos && out[0] == '-')
        out.erase(0, 1);
    return out;
}

// Markdown punctuation in ids and names is backslash-escaped, so a table keeps its
// cells; an underscore inside a word stays as it is; a line break becomes a space.
inline std::string md(const std::string& text) {
    const auto is_word = [&](std::size_t i) {
        return i < text.size() && std::isalnum(static_cast<unsigned char>(text[i])) != 0;
    };
    std::string out;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        const bool escape =
            c == '_' ? !(i > 0 && is_word(i - 1) && is_word(i + 1))
                     : std::string_view("\\`*[]<>|&#").find(c) != std::string_view::npos;
        if (escape) out += '\\';
        out += c == '\n' ? ' ' : c;
    }
    return out;
}

// One CSV cell (RFC 4180): ids and IFC names may hold commas, quotes or line breaks,
// so such a cell is quoted with its quotes doubled.
inline std::string csv_cell(const std::string& text) {
    if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
    std::string quoted = "\"";
    for (const char c : text) {
        if (c == '"') quoted += '"';
        quoted += c;
    }
    return quoted + "\"";
}

}  // namespace deltaseek::textfmt
