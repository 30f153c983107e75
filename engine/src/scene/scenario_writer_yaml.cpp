#include "deltaseek/scenario_writer.h"

#include <cstdint>
#include <cstdio>
#include <regex>
#include <string_view>
#include <utility>

#include "deltaseek/atomic_file.h"
#include "io/python_repr.h"

namespace deltaseek {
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

std::string scalar(const std::string& text) {
    if (!is_printable_ascii(text)) return double_quoted(text);
    if (can_be_plain(text)) return text;
    std::string out = "'";
    for (const char c : text) {
        if (c == '\'') out += '\'';
        out += c;
    }
    return out + "'";
}

class Writer {
  public:
    void key(int indent, const char* name) {
        out_.append(static_cast<std::size_t>(indent), ' ');
        out_ += name;
        out_ += ':';
    }
    // `name: value` on one line; an item's first key comes after its "- ".
    void text(int indent, const char* name, const std::string& value) {
        key(indent, name);
        out_ += ' ' + scalar(value) + '\n';
    }
    void number(int indent, const char* name, double value) {
        key(indent, name);
        out_ += ' ' + python_repr(value) + '\n';
    }
    void integer(int indent, const char* name, long long value) {
        key(indent, name);
        out_ += ' ' + std::to_string(value) + '\n';
    }
    void boolean(int indent, const char* name, bool value) {
        key(indent, name);
        out_ += value ? " true\n" : " false\n";
    }
    // A list of numbers: PyYAML writes block sequences in a mapping at the key's
    // own indent.
    template <typename Vector>
    void numbers(int indent, const char* name, const Vector& values) {
        key(indent, name);
        out_ += '\n';
        for (Eigen::Index i = 0; i < values.size(); ++i) {
            out_.append(static_cast<std::size_t>(indent), ' ');
            out_ += "- " + python_repr(values[i]) + '\n';
        }
    }
    void open(int indent, const char* name) {
        key(indent, name);
        out_ += '\n';
    }
    // Starts a list item: "- " at `indent`, its first key written by the next call
    // with indent 0.
    void item(int indent) {
        out_.append(static_cast<std::size_t>(indent), ' ');
        out_ += "- ";
    }
    void raw(const std::string& text) { out_ += text; }
    const std::string& str() const { return out_; }

  private:
    std::string out_;
};

void write_element(Writer& w, int indent, const Element& e) {
    w.text(indent, "id", e.id);
    w.text(indent, "ifc_class", e.ifc_class);
    w.text(indent, "name", e.name);
    w.open(indent, "pose");
    w.numbers(indent + 2, "xyz", e.pose.xyz);
    w.numbers(indent + 2, "rpy", e.pose.rpy);
    w.open(indent, "geometry");
    w.text(indent + 2, "type", to_string(e.geometry.type));
    switch (e.geometry.type) {
        case GeometryType::kBox:
            w.numbers(indent + 2, "size", e.geometry.size);
            break;
        case GeometryType::kMesh:
            w.numbers(indent + 2, "size", e.geometry.size);
            w.text(indent + 2, "file", e.geometry.mesh_file);
            break;
        case GeometryType::kCylinder:
            w.number(indent + 2, "radius", e.geometry.radius);
            w.number(indent + 2, "length", e.geometry.length);
            break;
        case GeometryType::kSphere:
            w.number(indent + 2, "radius", e.geometry.radius);
            break;
    }
    w.open(indent, "material");
    w.numbers(indent + 2, "rgba", e.rgba);
    w.boolean(indent, "static", e.is_static);
    w.boolean(indent, "collision", e.collision);
}

void write_change(Writer& w, const Change& c) {
    constexpr int kIndent = 2;  // an item's keys after "- "
    w.item(0);
    w.text(0, "id", c.id);
    w.text(kIndent, "type", to_string(c.type));
    if (c.type != ChangeType::kUnexpected) w.text(kIndent, "target", c.target);
    w.number(kIndent, "severity", c.severity);
    if (!c.observability_class.empty()) w.text(kIndent, "class", c.observability_class);
    switch (c.type) {
        case ChangeType::kDisplaced:
            w.numbers(kIndent, "translation", c.translation);
            break;
        case ChangeType::kRotated:
            w.numbers(kIndent, "rotation", c.rotation);
            break;
        case ChangeType::kResized:
            w.numbers(kIndent, "scale_factors", c.scale_factors);
            break;
        case ChangeType::kUnexpected:
            if (c.element) {
                w.open(kIndent, "element");
                write_element(w, kIndent + 2, *c.element);
            }
            break;
        case ChangeType::kMissing:
            break;
    }
}

}  // namespace

std::string scenario_yaml(const Scenario& scenario) {
    Writer w;
    w.integer(0, "schema_version", 1);
    w.open(0, "scenario");
    w.text(2, "id", scenario.id);
    w.integer(2, "seed", scenario.seed);
    w.text(2, "description", scenario.description);
    if (scenario.density) w.number(2, "density", *scenario.density);
    if (scenario.unexpected_rate)
        w.number(2, "unexpected_rate", *scenario.unexpected_rate);
    if (scenario.changes.empty()) {
        w.raw("deviations: []\n");
        return w.str();
    }
    w.open(0, "deviations");
    for (const Change& change : scenario.changes) write_change(w, change);
    return w.str();
}

void write_scenario(const Scenario& scenario, const std::string& path) {
    write_file_atomically(path, scenario_yaml(scenario));
}

}  // namespace deltaseek
