#include <algorithm>
#include <array>
#include <cctype>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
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
    std::string name;   // "IFCSIUNIT"
    std::string args;   // inside the outer parentheses
    int line = 0;       // 1-based line where the statement starts
    int args_line = 0;  // line of the first character of args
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

// One line of the file for a message: printable ASCII, at most 40 characters.
std::string excerpt(std::string_view s) {
    std::string out;
    for (const char c : s.substr(0, 40)) {
        const auto u = static_cast<unsigned char>(c);
        out += (u >= 0x20 && u < 0x7F) ? c : '?';
    }
    return s.size() > 40 ? out + "..." : out;
}

// IFC's compressed GUID: 22 characters of its base-64 alphabet.
bool is_global_id(const std::string& id) {
    return id.size() == 22 && std::all_of(id.begin(), id.end(), [](char c) {
               return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '$';
           });
}

// Splits the file into ';'-terminated statements, honouring strings and comments,
// and checks the parentheses: balanced within each statement and at most
// kMaxNesting deep. A comment's line breaks are kept in the statement's text, so a
// position in it maps back to its line.
std::vector<Statement> split_statements(const std::string& path, const std::string& text,
                                        int& lines) {
    std::vector<Statement> out;
    Statement current;
    int line = 1;
    bool in_string = false;
    int string_line = 0;
    int depth = 0;
    std::array<int, kMaxNesting + 1> open_line{};  // line of each open '('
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
            const int breaks =
                static_cast<int>(std::count(text.begin() + static_cast<long>(i),
                                            text.begin() + static_cast<long>(end), '\n'));
            line += breaks;
            if (!current.text.empty()) current.text.append(breaks, '\n');
            i = end + 1;
            continue;
        }
        // ISO 10303-21 text outside strings is printable ASCII and blanks; anything
        // else is a damaged file (a flipped byte in `.LENGTHUNIT.` would otherwise
        // drop the unit and scale the model silently).
        const auto byte = static_cast<unsigned char>(c);
        if ((byte < 0x20 && c != '\n' && c != '\r' && c != '\t') || byte > 0x7E) {
            char hex[8];
            std::snprintf(hex, sizeof hex, "0x%02X", byte);
            throw InputError(path, line,
                             std::string("byte ") + hex +
                                 " outside a string: not STEP text (printable ASCII)");
        }
        if (current.text.empty() && std::isspace(byte)) continue;
        if (current.text.empty()) current.line = line;
        if (c == '\'') {
            in_string = true;
            string_line = line;
        } else if (c == '(') {
            if (depth == kMaxNesting) {
                throw InputError(path, line,
                                 "parentheses nested more than " +
                                     std::to_string(kMaxNesting) +
                                     " deep (IFC nests a few levels): not an IFC model");
            }
            open_line[depth++] = line;
        } else if (c == ')') {
            if (depth == 0) {
                throw InputError(path, line, "')' without a matching '('");
            }
            --depth;
        } else if (c == ';') {
            if (depth > 0) {
                throw InputError(
                    path, open_line[depth - 1],
                    "'(' not closed before the ';' on line " + std::to_string(line));
            }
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

// Entity ids up to 18 digits (assimp keeps them in 64 bits).
constexpr std::size_t kMaxIdDigits = 18;

// "#12" -> 12; 0 when not a reference.
long reference(const std::string& s) {
    if (s.size() < 2 || s.size() > kMaxIdDigits + 1 || s[0] != '#') return 0;
    long id = 0;
    for (std::size_t i = 1; i < s.size(); ++i) {
        if (!std::isdigit(static_cast<unsigned char>(s[i]))) return 0;
        id = id * 10 + (s[i] - '0');
    }
    return id;
}

// A STEP keyword: a letter, then letters, digits and '_'.
bool is_keyword(std::string_view s) {
    if (s.empty() || !std::isalpha(static_cast<unsigned char>(s[0]))) return false;
    return std::all_of(s.begin(), s.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
    });
}

// "#12=IFCWALL(...)" or the complex form "#12=(IFCA(...)IFCB(...))"; line is the
// statement's first line.
bool parse_entity(const std::string& text, int line, long& id, Entity& entity) {
    if (text.empty() || text[0] != '#') return false;
    const std::size_t eq = text.find('=');
    if (eq == std::string::npos) return false;
    id = reference(trim(std::string_view(text).substr(0, eq)));
    const std::string rest = trim(std::string_view(text).substr(eq + 1));
    const std::size_t open = rest.find('(');
    if (id == 0 || open == std::string::npos || rest.back() != ')') return false;
    entity.name = upper(trim(std::string_view(rest).substr(0, open)));
    if (!entity.name.empty() && !is_keyword(entity.name)) return false;
    entity.args = rest.substr(open + 1, rest.size() - open - 2);
    entity.line = line;
    const std::size_t args_start = text.size() - rest.size() + open + 1;
    entity.args_line =
        line + static_cast<int>(std::count(
                   text.begin(), text.begin() + static_cast<long>(args_start), '\n'));
    return true;
}

// Every "#n" outside strings in `args`: calls visit(id, line), or throws for an id
// too long to be one.
template <typename Visit>
void for_each_reference(const std::string& path, const Entity& e, Visit visit) {
    int line = e.args_line;
    bool in_string = false;
    const std::string& a = e.args;
    for (std::size_t i = 0; i < a.size(); ++i) {
        const char c = a[i];
        if (c == '\n') ++line;
        if (in_string) {
            if (c == '\'') in_string = false;  // '' reads as close and reopen
            continue;
        }
        if (c == '\'') {
            in_string = true;
        } else if (c == '#') {
            std::size_t j = i + 1;
            long id = 0;
            while (j < a.size() && std::isdigit(static_cast<unsigned char>(a[j]))) {
                if (j - i > kMaxIdDigits) {
                    const std::size_t digits = a.find_first_not_of("0123456789", i + 1);
                    throw InputError(
                        path, line,
                        "entity reference #" + excerpt(a.substr(i + 1, digits - i - 1)) +
                            " has more than " + std::to_string(kMaxIdDigits) + " digits");
                }
                id = id * 10 + (a[j] - '0');
                ++j;
            }
            if (j == i + 1) {
                throw InputError(path, line, "'#' not followed by an entity number");
            }
            visit(id, line);
            i = j - 1;
        }
    }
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

// A control character becomes a space, and a value that is no character (a lone
// surrogate, past U+10FFFF) U+FFFD, so a name stays one line of valid UTF-8.
void append_utf8(std::string& out, std::uint32_t cp) {
    if (cp < 0x20 || cp == 0x7F) cp = ' ';
    if ((cp >= 0xD800 && cp < 0xE000) || cp > 0x10FFFF) cp = 0xFFFD;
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

// `s` with each byte that does not start a well-formed UTF-8 sequence replaced by
// U+FFFD and control characters by spaces (raw bytes in a STEP string are outside
// ISO 10303-21's alphabet, but exporters write UTF-8).
std::string valid_utf8(const std::string& s) {
    std::string out;
    out.reserve(s.size());
    for (std::size_t i = 0; i < s.size();) {
        const auto b = static_cast<unsigned char>(s[i]);
        const std::size_t n = b < 0x80           ? 1
                              : (b >> 5) == 0x6  ? 2
                              : (b >> 4) == 0xE  ? 3
                              : (b >> 3) == 0x1E ? 4
                                                 : 0;
        std::uint32_t cp = n == 1   ? b
                           : n == 2 ? (b & 0x1F)
                           : n == 3 ? (b & 0x0F)
                                    : (b & 0x07);
        bool ok = n > 0 && i + n <= s.size();
        for (std::size_t k = 1; ok && k < n; ++k) {
            const auto c = static_cast<unsigned char>(s[i + k]);
            ok = (c >> 6) == 0x2;
            cp = (cp << 6) | (c & 0x3F);
        }
        static const std::uint32_t kMin[] = {0, 0, 0x80, 0x800, 0x10000};
        if (ok && cp >= kMin[n]) {
            append_utf8(out, cp);
            i += n;
        } else {
            append_utf8(out, 0xFFFD);
            ++i;
        }
    }
    return out;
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
    return valid_utf8(out);
}

IfcStepInfo scan_ifc_step(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path, "cannot open the IFC file");
    std::error_code ec;
    const std::uintmax_t bytes = std::filesystem::file_size(path, ec);
    if (!ec && bytes > kMaxIfcBytes) {
        throw InputError(path, "the file holds " + std::to_string(bytes >> 20) +
                                   " MiB; deltaseek reads IFC files up to " +
                                   std::to_string(kMaxIfcBytes >> 20) + " MiB");
    }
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
    text = std::string();

    // ISO-10303-21; HEADER; ... ENDSEC; DATA; ... ENDSEC; [DATA; ... ENDSEC;]
    // END-ISO-10303-21;
    enum class Section { kStart, kBeforeHeader, kHeader, kBetween, kData, kEnd };
    Section section = Section::kStart;
    bool saw_data = false;
    std::vector<Entity> entities;  // in file order
    std::unordered_map<long, std::size_t> index;
    entities.reserve(statements.size());
    index.reserve(statements.size());
    for (const Statement& st : statements) {
        const std::string head =
            upper(st.text.substr(0, std::min<std::size_t>(st.text.size(), 20)));
        const bool is_data = head == "DATA" || head.rfind("DATA(", 0) == 0;
        const bool is_endsec = head == "ENDSEC";
        const bool is_end = head == "END-ISO-10303-21";
        switch (section) {
            case Section::kStart:
                section = Section::kBeforeHeader;  // ISO-10303-21, checked above
                continue;
            case Section::kBeforeHeader:
                if (head != "HEADER") {
                    throw InputError(path, st.line,
                                     "HEADER; expected after ISO-10303-21;, got '" +
                                         excerpt(st.text) + "'");
                }
                section = Section::kHeader;
                continue;
            case Section::kHeader:
                if (is_endsec) {
                    section = Section::kBetween;
                } else if (is_data || is_end) {
                    throw InputError(path, st.line,
                                     "the header section is not closed with ENDSEC;");
                } else if (head.rfind("FILE_SCHEMA", 0) == 0) {
                    const std::size_t q0 = st.text.find('\'');
                    const std::size_t q1 = st.text.find('\'', q0 + 1);
                    if (q0 != std::string::npos && q1 != std::string::npos) {
                        info.schema = upper(st.text.substr(q0 + 1, q1 - q0 - 1));
                    }
                }
                continue;
            case Section::kBetween:
                if (is_data) {
                    section = Section::kData;
                    saw_data = true;
                } else if (is_end && saw_data) {
                    section = Section::kEnd;
                } else if (is_end) {
                    throw InputError(path, st.line, "the file has no DATA section");
                } else {
                    throw InputError(path, st.line,
                                     "DATA; or END-ISO-10303-21; expected after ENDSEC;, "
                                     "got '" +
                                         excerpt(st.text) + "'");
                }
                continue;
            case Section::kData:
                break;
            case Section::kEnd:
                throw InputError(
                    path, st.line,
                    "text after END-ISO-10303-21;: '" + excerpt(st.text) + "'");
        }
        if (is_endsec) {
            section = Section::kBetween;
            continue;
        }
        long id = 0;
        Entity entity;
        if (!parse_entity(st.text, st.line, id, entity)) {
            throw InputError(path, st.line,
                             "an entity instance '#id=NAME(...);' expected in the DATA "
                             "section, got '" +
                                 excerpt(st.text) + "'");
        }
        const auto [it, added] = index.emplace(id, entities.size());
        if (!added) {
            throw InputError(path, st.line,
                             "entity #" + std::to_string(id) +
                                 " is defined twice (first on line " +
                                 std::to_string(entities[it->second].line) + ")");
        }
        entities.push_back(std::move(entity));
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
    if (section != Section::kEnd) {
        throw InputError(path, info.lines,
                         "the file is truncated: it stops before the closing "
                         "END-ISO-10303-21; (" +
                             std::to_string(entities.size()) + " entities read)");
    }
    info.entity_lines.reserve(index.size());
    for (const auto& [id, at] : index) info.entity_lines.emplace(id, entities[at].line);
    for (const Entity& e : entities) {
        for_each_reference(path, e, [&](long id, int line) {
            if (!index.count(id)) {
                throw InputError(path, line,
                                 "#" + std::to_string(id) +
                                     " refers to an entity the file does not define");
            }
        });
    }

    // Length unit: IFCUNITASSIGNMENT -> IFCSIUNIT(.LENGTHUNIT., prefix) or
    // IFCCONVERSIONBASEDUNIT(.LENGTHUNIT., 'FOOT', IFCMEASUREWITHUNIT(value, SI unit)).
    const auto find = [&](long id) -> const Entity* {
        const auto it = index.find(id);
        return it == index.end() ? nullptr : &entities[it->second];
    };
    const auto si_factor = [&](const Entity& e, std::string* name) {
        const std::vector<std::string> a = split_args(e.args);
        if (a.size() < 4) return 1.0;
        if (name) *name = si_prefix_name(upper(a[2])) + si_prefix_name(upper(a[3]));
        return si_prefix(upper(a[2]));
    };
    for (const Entity& e : entities) {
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
                // The value is typed, IFCLENGTHMEASURE(0.3048); an untyped or empty
                // first argument has no factor (reported below).
                const std::size_t open = m.empty() ? std::string::npos : m[0].find('(');
                const double value = open == std::string::npos
                                         ? 0.0
                                         : std::strtod(m[0].c_str() + open + 1, nullptr);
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
    for (const Entity& e : entities) {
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
        // The GlobalId is the element id: 22 characters of IFC's base-64 alphabet, and
        // two products with one id would make a manifest that names two elements alike.
        const std::string global_id = a[0].substr(1, 22);
        if (!is_global_id(global_id)) {
            throw InputError(path, e.line,
                             "the GlobalId of this " + e.name +
                                 " is not 22 characters of 0-9, A-Z, a-z, _ and $");
        }
        const auto [it, added] = info.products.emplace(global_id, std::move(product));
        if (!added) {
            throw InputError(path, e.line,
                             "GlobalId '" + it->first + "' of this " + e.name +
                                 " is already the GlobalId of the " +
                                 it->second.step_class + " on line " +
                                 std::to_string(it->second.line) +
                                 " (a GlobalId names one product)");
        }
    }
    return info;
}

}  // namespace deltaseek
