#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string_view>
#include <vector>

#include "deltaseek/error.h"
#include "scene/ifc_step_scan.h"

namespace deltaseek {
namespace {

struct Statement {
    std::string text;  // without the closing ';', comments removed
    int line = 0;      // 1-based line where it starts
};

struct Entity {
    std::string name;  // "IFCSIUNIT"
    std::string args;  // inside the outer parentheses
    int line = 0;
};

std::string upper(std::string s) {
    for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    return s;
}

std::string trim(std::string_view s) {
    std::size_t b = 0, e = s.size();
    while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
    while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
    return std::string(s.substr(b, e - b));
}

// Splits the file into ';'-terminated statements, honouring strings and comments.
std::vector<Statement> split_statements(const std::string& path, const std::string& text,
                                        int& lines) {
    std::vector<Statement> out;
    Statement current;
    int line = 1;
    bool in_string = false;
    int string_line = 0;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (c == '\n') ++line;
        if (in_string) {
            current.text += c;
            if (c == '\'') {
                if (i + 1 < text.size() && text[i + 1] == '\'') {
                    current.text += text[++i];
                } else {
                    in_string = false;
                }
            }
            continue;
        }
        if (c == '/' && i + 1 < text.size() && text[i + 1] == '*') {
            const std::size_t end = text.find("*/", i + 2);
            if (end == std::string::npos) {
                throw InputError(
                    path, line,
                    "comment never closed: the file is truncated or not STEP text");
            }
            line +=
                static_cast<int>(std::count(text.begin() + static_cast<long>(i),
                                            text.begin() + static_cast<long>(end), '\n'));
            i = end + 1;
            continue;
        }
        if (current.text.empty() && std::isspace(static_cast<unsigned char>(c))) continue;
        if (current.text.empty()) current.line = line;
        if (c == '\'') {
            in_string = true;
            string_line = line;
        }
        if (c == ';') {
            current.text = trim(current.text);
            out.push_back(std::move(current));
            current = Statement{};
            continue;
        }
        current.text += c;
    }
    lines = line;
    if (in_string) {
        throw InputError(path, string_line,
                         "string never closed: the file is truncated or not STEP text");
    }
    if (!trim(current.text).empty()) {
        throw InputError(path, current.line,
                         "the file stops in the middle of a statement (truncated: no "
                         "END-ISO-10303-21;)");
    }
    return out;
}

// Top-level comma split of an argument list (no outer parentheses).
std::vector<std::string> split_args(std::string_view args) {
    std::vector<std::string> out;
    int depth = 0;
    bool in_string = false;
    std::size_t start = 0;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const char c = args[i];
        if (in_string) {
            if (c == '\'') {
                if (i + 1 < args.size() && args[i + 1] == '\'') {
                    ++i;
                } else {
                    in_string = false;
                }
            }
            continue;
        }
        if (c == '\'')
            in_string = true;
        else if (c == '(')
            ++depth;
        else if (c == ')')
            --depth;
        else if (c == ',' && depth == 0) {
            out.push_back(trim(args.substr(start, i - start)));
            start = i + 1;
        }
    }
    out.push_back(trim(args.substr(start)));
    return out;
}

std::string strip_parens(const std::string& s) {
    if (s.size() >= 2 && s.front() == '(' && s.back() == ')')
        return s.substr(1, s.size() - 2);
    return s;
}

// "#12" -> 12; 0 when not a reference.
long reference(const std::string& s) {
    if (s.size() < 2 || s[0] != '#') return 0;
    char* end = nullptr;
    const long id = std::strtol(s.c_str() + 1, &end, 10);
    return (end && *end == '\0') ? id : 0;
}

bool parse_entity(const std::string& text, long& id, Entity& entity) {
    if (text.empty() || text[0] != '#') return false;
    const std::size_t eq = text.find('=');
    if (eq == std::string::npos) return false;
    id = reference(trim(std::string_view(text).substr(0, eq)));
    const std::string rest = trim(std::string_view(text).substr(eq + 1));
    const std::size_t open = rest.find('(');
    if (id == 0 || open == std::string::npos || rest.back() != ')') return false;
    entity.name = upper(trim(std::string_view(rest).substr(0, open)));
    entity.args = rest.substr(open + 1, rest.size() - open - 2);
    return true;
}

double si_prefix(const std::string& prefix) {
    static const std::pair<const char*, double> kPrefixes[] = {
        {".EXA.", 1e18},  {".PETA.", 1e15},  {".TERA.", 1e12},  {".GIGA.", 1e9},
        {".MEGA.", 1e6},  {".KILO.", 1e3},   {".HECTO.", 1e2},  {".DECA.", 1e1},
        {".DECI.", 1e-1}, {".CENTI.", 1e-2}, {".MILLI.", 1e-3}, {".MICRO.", 1e-6},
        {".NANO.", 1e-9}, {".PICO.", 1e-12}};
    for (const auto& [name, factor] : kPrefixes) {
        if (prefix == name) return factor;
    }
    return 1.0;
}

std::string si_prefix_name(const std::string& prefix) {
    if (prefix.size() > 2 && prefix.front() == '.')
        return prefix.substr(1, prefix.size() - 2);
    return "";
}

void append_utf8(std::string& out, std::uint32_t cp) {
    if (cp < 0x80) {
        out += static_cast<char>(cp);
    } else if (cp < 0x800) {
        out += static_cast<char>(0xC0 | (cp >> 6));
        out += static_cast<char>(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
        out += static_cast<char>(0xE0 | (cp >> 12));
        out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
        out += static_cast<char>(0x80 | (cp & 0x3F));
    } else {
        out += static_cast<char>(0xF0 | (cp >> 18));
        out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
        out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
        out += static_cast<char>(0x80 | (cp & 0x3F));
    }
}

std::uint32_t hex_value(std::string_view s) {
    return static_cast<std::uint32_t>(std::strtoul(std::string(s).c_str(), nullptr, 16));
}

}  // namespace

std::string decode_step_string(const std::string& literal) {
    if (literal.size() < 2 || literal.front() != '\'' || literal.back() != '\'')
        return "";
    const std::string s = literal.substr(1, literal.size() - 2);
    std::string out;
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (s[i] == '\'' && i + 1 < s.size() && s[i + 1] == '\'') {
            out += '\'';
            ++i;
        } else if (s.compare(i, 3, "\\X\\") == 0 && i + 5 <= s.size()) {
            append_utf8(out, hex_value(std::string_view(s).substr(i + 3, 2)));
            i += 4;
        } else if ((s.compare(i, 4, "\\X2\\") == 0 || s.compare(i, 4, "\\X4\\") == 0)) {
            const std::size_t width = s[i + 2] == '2' ? 4 : 8;
            const std::size_t end = s.find("\\X0\\", i + 4);
            if (end == std::string::npos) {
                out += s.substr(i);
                break;
            }
            for (std::size_t k = i + 4; k + width <= end; k += width) {
                std::uint32_t cp = hex_value(std::string_view(s).substr(k, width));
                if (width == 4 && cp >= 0xD800 && cp < 0xDC00 && k + 2 * width <= end) {
                    const std::uint32_t low =
                        hex_value(std::string_view(s).substr(k + 4, 4));
                    cp = 0x10000 + ((cp - 0xD800) << 10) + (low - 0xDC00);
                    k += width;
                }
                append_utf8(out, cp);
            }
            i = end + 3;
        } else if (s.compare(i, 3, "\\S\\") == 0 && i + 3 < s.size()) {
            append_utf8(out, static_cast<unsigned char>(s[i + 3]) + 128u);
            i += 3;
        } else if (s.compare(i, 2, "\\\\") == 0) {
            out += '\\';
            ++i;
        } else if (s[i] == '\\' && i + 3 < s.size() && s[i + 1] == 'P' &&
                   s[i + 3] == '\\') {
            i += 3;  // code page switch: ignored
        } else {
            out += s[i];
        }
    }
    return out;
}

IfcStepInfo scan_ifc_step(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path, "cannot open the IFC file");
    std::ostringstream buffer;
    buffer << in.rdbuf();
    std::string text = buffer.str();
    if (text.compare(0, 3, "\xEF\xBB\xBF") == 0) text.erase(0, 3);

    IfcStepInfo info;
    const std::size_t first = text.find_first_not_of(" \t\r\n");
    if (first == std::string::npos || text.compare(first, 13, "ISO-10303-21;") != 0) {
        throw InputError(
            path, 1, "not an IFC file: STEP text starting with ISO-10303-21; expected");
    }
    const std::vector<Statement> statements = split_statements(path, text, info.lines);

    // HEADER ... ENDSEC; DATA; ... ENDSEC; END-ISO-10303-21;
    bool in_data = false, saw_data_end = false, saw_end = false;
    std::unordered_map<long, Entity> entities;
    entities.reserve(statements.size());
    for (const Statement& st : statements) {
        const std::string head =
            upper(st.text.substr(0, std::min<std::size_t>(st.text.size(), 20)));
        if (!in_data) {
            if (head.rfind("FILE_SCHEMA", 0) == 0) {
                const std::size_t q0 = st.text.find('\'');
                const std::size_t q1 = st.text.find('\'', q0 + 1);
                if (q0 != std::string::npos && q1 != std::string::npos) {
                    info.schema = upper(st.text.substr(q0 + 1, q1 - q0 - 1));
                }
            } else if (head == "DATA") {
                in_data = true;
            } else if (head == "END-ISO-10303-21") {
                saw_end = true;
            }
            continue;
        }
        if (head == "ENDSEC") {
            in_data = false;
            saw_data_end = true;
            continue;
        }
        long id = 0;
        Entity entity;
        if (parse_entity(st.text, id, entity)) {
            entity.line = st.line;
            entities.emplace(id, std::move(entity));
        }
    }
    if (info.schema.empty()) {
        throw InputError(path, "no FILE_SCHEMA in the header: not an IFC file");
    }
    if (info.schema.rfind("IFC2X3", 0) != 0) {
        const bool newer =
            info.schema.rfind("IFC4", 0) == 0 || info.schema.rfind("IFC5", 0) == 0;
        throw InputError(
            path, "the file is " + info.schema + (newer ? "; " : ", not IFC2X3; ") +
                      "assimp 5.2, which deltaseek uses to read IFC, reads IFC2X3 only. "
                      "Export the model as IFC2X3 (Coordination View 2.0) and import "
                      "that");
    }
    if (!saw_data_end || !saw_end ||
        upper(statements.back().text) != "END-ISO-10303-21") {
        throw InputError(path, info.lines,
                         "the file is truncated: it stops before the closing "
                         "END-ISO-10303-21; (" +
                             std::to_string(entities.size()) + " entities read)");
    }

    // Length unit: IFCUNITASSIGNMENT -> IFCSIUNIT(.LENGTHUNIT., prefix) or
    // IFCCONVERSIONBASEDUNIT(.LENGTHUNIT., 'FOOT', IFCMEASUREWITHUNIT(value, SI unit)).
    const auto find = [&](long id) -> const Entity* {
        const auto it = entities.find(id);
        return it == entities.end() ? nullptr : &it->second;
    };
    const auto si_factor = [&](const Entity& e, std::string* name) {
        const std::vector<std::string> a = split_args(e.args);
        if (a.size() < 4) return 1.0;
        if (name) *name = si_prefix_name(upper(a[2])) + si_prefix_name(upper(a[3]));
        return si_prefix(upper(a[2]));
    };
    for (const auto& [id, e] : entities) {
        if (e.name != "IFCUNITASSIGNMENT") continue;
        for (const std::string& ref : split_args(strip_parens(e.args))) {
            const Entity* unit = find(reference(ref));
            if (!unit) continue;
            const std::vector<std::string> a = split_args(unit->args);
            if (a.size() < 2 || upper(a[1]) != ".LENGTHUNIT.") continue;
            if (unit->name == "IFCSIUNIT") {
                info.metres_per_unit = si_factor(*unit, &info.length_unit);
                info.length_unit_declared = true;
            } else if (unit->name == "IFCCONVERSIONBASEDUNIT" && a.size() >= 4) {
                info.length_unit = decode_step_string(a[2]);
                const Entity* measure = find(reference(a[3]));
                if (!measure || measure->name != "IFCMEASUREWITHUNIT") {
                    throw InputError(path, unit->line,
                                     "conversion-based length unit without a measure");
                }
                const std::vector<std::string> m = split_args(measure->args);
                const std::size_t open = m[0].find('(');
                const double value = std::strtod(m[0].c_str() + open + 1, nullptr);
                double base = 1.0;
                if (m.size() > 1) {
                    if (const Entity* si = find(reference(m[1]));
                        si && si->name == "IFCSIUNIT") {
                        base = si_factor(*si, nullptr);
                    }
                }
                if (open == std::string::npos || !(value > 0.0)) {
                    throw InputError(path, measure->line,
                                     "length unit '" + info.length_unit +
                                         "' has no positive conversion factor");
                }
                info.metres_per_unit = value * base;
                info.length_unit_declared = true;
            }
        }
    }

    // Products: GlobalId first, Representation (7th attribute) an
    // IFCPRODUCTDEFINITIONSHAPE.
    static const char* kNotBody[] = {"'AXIS'",       "'FOOTPRINT'", "'BOX'",
                                     "'ANNOTATION'", "'PROFILE'",   "'PLAN'"};
    for (const auto& [id, e] : entities) {
        if (e.args.size() < 24 || e.args[0] != '\'' || e.args[23] != '\'') continue;
        const std::vector<std::string> a = split_args(e.args);
        if (a.size() < 7) continue;
        const Entity* shape = find(reference(a[6]));
        if (!shape || shape->name != "IFCPRODUCTDEFINITIONSHAPE") continue;
        StepProduct product;
        product.step_class = e.name;
        product.name = decode_step_string(a[2]);
        product.line = e.line;
        const std::vector<std::string> s = split_args(shape->args);
        if (s.size() >= 3) {
            for (const std::string& ref : split_args(strip_parens(s[2]))) {
                const Entity* rep = find(reference(ref));
                if (!rep) continue;
                const std::vector<std::string> r = split_args(rep->args);
                const std::string identifier = r.size() > 1 ? upper(r[1]) : "";
                if (std::none_of(std::begin(kNotBody), std::end(kNotBody),
                                 [&](const char* k) { return identifier == k; })) {
                    product.has_body = true;
                }
            }
        }
        info.products.emplace(a[0].substr(1, 22), std::move(product));
    }
    return info;
}

}  // namespace deltaseek
