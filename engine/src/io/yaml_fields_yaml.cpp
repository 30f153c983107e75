#include "io/yaml_fields_yaml.h"
#include "deltaseek/error.h"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string_view>
#include <unordered_map>

#include <yaml-cpp/eventhandler.h>

namespace deltaseek::yaml {

namespace {

int line_of_mark(const YAML::Mark& mark) { return mark.line >= 0 ? mark.line + 1 : 1; }

// Walks the parser's events once before the node tree is built: yaml-cpp keeps one of
// two equal keys without a word, and its parser recurses once per nesting level.
class StructureCheck : public YAML::EventHandler {
  public:
    explicit StructureCheck(std::string path) : path_(std::move(path)) {}

    void OnDocumentStart(const YAML::Mark& mark) override {
        if (++documents_ > 1) {
            throw InputError(path_, line_of_mark(mark),
                             "a second YAML document; a deltaseek file holds one");
        }
    }
    void OnDocumentEnd() override {}
    void OnNull(const YAML::Mark& mark, YAML::anchor_t) override { node(mark, "~"); }
    void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { node(mark, {}); }
    void OnScalar(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t,
                  const std::string& value) override {
        node(mark, value);
        if (tag == "?") check_number(mark, value);  // plain (unquoted) scalars only
    }
    void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                         YAML::EmitterStyle::value) override {
        node(mark, {});
        open(mark, false);
    }
    void OnSequenceEnd() override { frames_.pop_back(); }
    void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                    YAML::EmitterStyle::value) override {
        node(mark, {});
        open(mark, true);
    }
    void OnMapEnd() override { frames_.pop_back(); }

  private:
    struct Frame {
        bool is_map = false;
        bool next_is_key = true;
        std::unordered_map<std::string, int> key_lines;
        std::string last_key;  // map: the key of the value being read
        int index = -1;        // list: the item being read
    };

    // The value being read as the loaders name it: 'start'[0], 'far'.
    std::string what() const {
        std::string suffix;
        for (auto it = frames_.rbegin(); it != frames_.rend(); ++it) {
            if (it->is_map) return "'" + it->last_key + "'" + suffix;
            suffix = "[" + std::to_string(it->index) + "]" + suffix;
        }
        return "a value" + suffix;
    }

    void open(const YAML::Mark& mark, bool is_map) {
        if (static_cast<int>(frames_.size()) >= kMaxNesting) {
            throw InputError(
                path_, line_of_mark(mark),
                "nested deeper than " + std::to_string(kMaxNesting) + " levels");
        }
        frames_.push_back({is_map, true, {}, {}, -1});
    }

    // A node starts; in a map every other node is a key. `key` is the scalar text
    // (absent for a list, map or alias used as a key: those are not compared).
    void node(const YAML::Mark& mark, const std::optional<std::string>& key) {
        if (frames_.empty()) return;
        Frame& frame = frames_.back();
        if (!frame.is_map) {
            ++frame.index;
            return;
        }
        const bool is_key = frame.next_is_key;
        frame.next_is_key = !frame.next_is_key;
        if (!is_key) return;
        frame.last_key = key.value_or("?");
        if (!key) return;
        const int line = line_of_mark(mark);
        if (const auto [it, inserted] = frame.key_lines.emplace(*key, line); !inserted) {
            throw InputError(path_, line,
                             "duplicate key " + quote_value(*key) + " (first at line " +
                                 std::to_string(it->second) + ")");
        }
    }

    // Every number in the file, whether deltaseek reads that field or not, is finite
    // and fits a double: a `.nan` in an ignored field is still a broken file.
    void check_number(const YAML::Mark& mark, const std::string& value) const {
        std::string lower;
        for (const char c : value) lower += static_cast<char>(std::tolower(c));
        const std::string_view bare =
            !lower.empty() && (lower[0] == '+' || lower[0] == '-')
                ? std::string_view(lower).substr(1)
                : std::string_view(lower);
        // YAML's own spellings anywhere; C's (inf, nan) inside a list, where every value
        // of a deltaseek file is a number (a mapping value `name: Nan` stays text).
        const bool in_list = !frames_.empty() && !frames_.back().is_map;
        if (bare == ".inf" || bare == ".nan" ||
            (in_list && (bare == "inf" || bare == "infinity" || bare == "nan"))) {
            throw InputError(
                path_, line_of_mark(mark),
                what() + " must be a finite number, got " + quote_value(value));
        }
        if (value.empty() ||
            value.find_first_not_of("0123456789+-.eE") != std::string::npos)
            return;
        errno = 0;
        char* end = nullptr;
        const double number = std::strtod(value.c_str(), &end);
        // ERANGE also flags subnormals, which read as themselves: only infinity
        // (overflow) and zero (underflow of a nonzero text) lose the value.
        if (end != value.c_str() + value.size() || errno != ERANGE ||
            (std::isfinite(number) && number != 0.0))
            return;
        throw InputError(
            path_, line_of_mark(mark),
            what() + " = " + value +
                (std::abs(number) > 1.0 ? " overflows a double"
                                        : " is too small for a double (reads as 0)"));
    }

    std::string path_;
    int documents_ = 0;
    std::vector<Frame> frames_;
};

// The 1-based line of the first byte that is not UTF-8, or 0 when all text is.
int first_bad_utf8_line(const std::string& text) {
    int line = 1;
    std::size_t i = 0;
    while (i < text.size()) {
        const auto c = static_cast<unsigned char>(text[i]);
        if (c == '\n') ++line;
        if (c < 0x80) {
            ++i;
            continue;
        }
        // Lead bytes C2..DF, E0..EF and F0..F4 start sequences of 2, 3 and 4 bytes.
        const std::size_t length = c >= 0xC2 && c <= 0xDF   ? 2
                                   : c >= 0xE0 && c <= 0xEF ? 3
                                   : c >= 0xF0 && c <= 0xF4 ? 4
                                                            : 0;
        if (length == 0 || i + length > text.size()) return line;
        // RFC 3629: no overlong forms, no surrogates, nothing beyond U+10FFFF.
        const auto second = static_cast<unsigned char>(text[i + 1]);
        if ((c == 0xE0 && second < 0xA0) || (c == 0xED && second > 0x9F) ||
            (c == 0xF0 && second < 0x90) || (c == 0xF4 && second > 0x8F))
            return line;
        for (std::size_t k = 1; k < length; ++k) {
            if ((static_cast<unsigned char>(text[i + k]) & 0xC0) != 0x80) return line;
        }
        i += length;
    }
    return 0;
}

}  // namespace

YAML::Node load_file(const std::string& path) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) throw InputError(path, "file not found");
    if (std::filesystem::is_directory(path, ec)) {
        throw InputError(path, "is a folder, expected a YAML file");
    }
    std::ifstream in(path);
    if (!in) throw InputError(path, "cannot open for reading");
    std::stringstream text;
    text << in.rdbuf();
    // YAML is Unicode text; a damaged byte would otherwise travel into names and
    // break the JSON written from them.
    if (const int line = first_bad_utf8_line(text.str()); line > 0) {
        throw InputError(path, line, "not UTF-8 text (a damaged or binary file?)");
    }
    try {
        {
            std::istringstream events(text.str());
            YAML::Parser parser(events);
            StructureCheck check(path);
            while (parser.HandleNextDocument(check)) {
            }
        }
        YAML::Node root = YAML::Load(text.str());
        if (!root.IsMap()) {
            throw InputError(path, root.IsNull() ? 1 : Fields::line_of(root),
                             root.IsNull() ? "empty file, expected a YAML map"
                                           : "expected a YAML map at the top level");
        }
        return root;
    } catch (const YAML::Exception& e) {
        throw InputError(path, line_of_mark(e.mark), "YAML syntax error: " + e.msg);
    }
}

Fields::Fields(std::string file, YAML::Node node, std::string context)
    : file_(std::move(file)), node_(std::move(node)), context_(std::move(context)) {}

int Fields::line_of(const YAML::Node& node) {
    const int line = node.Mark().line;
    return line >= 0 ? line + 1 : 0;
}

int Fields::schema_version(bool required) const {
    if (!required && !has("schema_version")) return 1;
    const int version = integer("schema_version");
    if (version != 1) {
        fail_at(this->required("schema_version"),
                "unknown schema_version " + std::to_string(version) +
                    " (this deltaseek reads version 1)");
    }
    return version;
}

void Fields::fail(const std::string& message) const { fail_at(node_, message); }

void Fields::fail_at(const YAML::Node& node, const std::string& message) const {
    const std::string prefix = context_.empty() ? "" : context_ + ": ";
    throw InputError(file_, line_of(node), prefix + message);
}

bool Fields::has(const std::string& key) const {
    return node_.IsMap() && node_[key].IsDefined() && !node_[key].IsNull();
}

YAML::Node Fields::required(const std::string& key) const {
    if (!node_.IsMap()) fail("expected a map with '" + key + "'");
    YAML::Node child = node_[key];
    if (!child.IsDefined() || child.IsNull()) fail("missing field '" + key + "'");
    return child;
}

Fields Fields::map(const std::string& key) const {
    YAML::Node child = required(key);
    if (!child.IsMap()) fail_at(child, "'" + key + "' must be a map");
    return Fields(file_, child, context_);
}

std::optional<Fields> Fields::optional_map(const std::string& key) const {
    if (!has(key)) return std::nullopt;
    return map(key);
}

std::vector<Fields> Fields::list_of_maps(const std::string& key) const {
    YAML::Node child = required(key);
    if (!child.IsSequence()) fail_at(child, "'" + key + "' must be a list");
    std::vector<Fields> items;
    for (const YAML::Node& item : child) {
        if (!item.IsMap()) fail_at(item, "each entry of '" + key + "' must be a map");
        items.emplace_back(file_, item, context_);
    }
    return items;
}

std::string Fields::string(const std::string& key) const {
    YAML::Node child = required(key);
    if (!child.IsScalar()) fail_at(child, "'" + key + "' must be text");
    return child.Scalar();
}

std::string Fields::string_or(const std::string& key, const std::string& fallback) const {
    return has(key) ? string(key) : fallback;
}

double Fields::to_number(const YAML::Node& value, const std::string& what) const {
    if (!value.IsScalar()) fail_at(value, what + " must be a number");
    const std::string& text = value.Scalar();
    double number = 0.0;
    try {
        number = value.as<double>();
    } catch (const YAML::Exception&) {
        errno = 0;
        const double parsed = std::strtod(text.c_str(), nullptr);
        if (errno == ERANGE && std::abs(parsed) > 1.0) {
            fail_at(value, what + " = " + cut_value(text) + " overflows a double");
        }
        fail_at(value, what + " must be a number, got " + quote_value(text));
    }
    if (!std::isfinite(number)) {
        fail_at(value, what + " must be a finite number, got " + quote_value(text));
    }
    if (number == 0.0) {
        // yaml-cpp reads 1e-400 as 0 without a word.
        errno = 0;
        char* end = nullptr;
        std::strtod(text.c_str(), &end);
        if (errno == ERANGE) {
            fail_at(value,
                    what + " = " + text + " is too small for a double (reads as 0)");
        }
    }
    return number;
}

namespace {

std::string short_number(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", value);
    return text;
}

}  // namespace

double Fields::to_number_in(const YAML::Node& value, const std::string& what,
                            const Range& range) const {
    const double number = to_number(value, what);
    if (number < range.lo || number > range.hi) {
        const std::string unit = *range.unit ? std::string(" ") + range.unit : "";
        fail_at(value, what + " = " + value.Scalar() + " is outside [" +
                           short_number(range.lo) + ", " + short_number(range.hi) + "]" +
                           unit);
    }
    return number;
}

double Fields::number(const std::string& key) const {
    return to_number(required(key), "'" + key + "'");
}

double Fields::number_or(const std::string& key, double fallback) const {
    return has(key) ? number(key) : fallback;
}

double Fields::positive(const std::string& key) const {
    const double value = number(key);
    if (value <= 0.0) {
        fail_at(required(key),
                "'" + key + "' must be > 0, got " + cut_value(required(key).Scalar()));
    }
    return value;
}

double Fields::number_in(const std::string& key, const Range& range) const {
    return to_number_in(required(key), "'" + key + "'", range);
}

double Fields::number_in_or(const std::string& key, const Range& range,
                            double fallback) const {
    return has(key) ? number_in(key, range) : fallback;
}

int Fields::integer(const std::string& key) const {
    YAML::Node child = required(key);
    const double value = to_number(child, "'" + key + "'");
    if (value != std::floor(value))
        fail_at(child, "'" + key + "' must be a whole number");
    if (value < std::numeric_limits<int>::min() ||
        value > std::numeric_limits<int>::max()) {
        fail_at(child, "'" + key + "' = " + cut_value(child.Scalar()) + " is outside [" +
                           std::to_string(std::numeric_limits<int>::min()) + ", " +
                           std::to_string(std::numeric_limits<int>::max()) + "]");
    }
    return static_cast<int>(value);
}

int Fields::integer_or(const std::string& key, int fallback) const {
    return has(key) ? integer(key) : fallback;
}

bool Fields::boolean_or(const std::string& key, bool fallback) const {
    if (!has(key)) return fallback;
    YAML::Node child = required(key);
    try {
        return child.as<bool>();
    } catch (const YAML::Exception&) {
        fail_at(child, "'" + key + "' must be true or false, got " +
                           quote_value(child.Scalar()));
    }
}

Eigen::VectorXd Fields::numbers(const std::string& key, int count) const {
    return numbers_of(required(key), count, "'" + key + "'");
}

Eigen::VectorXd Fields::numbers_of(const YAML::Node& value, int count,
                                   const std::string& what) const {
    return numbers_of(value, count, what,
                      Range{-std::numeric_limits<double>::infinity(),
                            std::numeric_limits<double>::infinity(), ""});
}

Eigen::VectorXd Fields::numbers_in(const std::string& key, int count,
                                   const Range& range) const {
    return numbers_of(required(key), count, "'" + key + "'", range);
}

Eigen::VectorXd Fields::numbers_of(const YAML::Node& value, int count,
                                   const std::string& what, const Range& range) const {
    if (!value.IsSequence() || static_cast<int>(value.size()) != count) {
        const std::string got =
            value.IsSequence() ? std::to_string(value.size()) : std::string("no list");
        fail_at(value, what + " needs " + std::to_string(count) + " numbers, got " + got);
    }
    Eigen::VectorXd values(count);
    for (int i = 0; i < count; ++i) {
        values[i] = to_number_in(value[i], what + "[" + std::to_string(i) + "]", range);
    }
    return values;
}

Eigen::Vector3d Fields::vector3(const std::string& key) const { return numbers(key, 3); }

Eigen::Vector3d Fields::vector3_or(const std::string& key,
                                   const Eigen::Vector3d& fallback) const {
    return has(key) ? vector3(key) : fallback;
}

Eigen::Vector3d Fields::vector3_in(const std::string& key, const Range& range) const {
    return numbers_in(key, 3, range);
}

Eigen::Vector3d Fields::vector3_in_or(const std::string& key, const Range& range,
                                      const Eigen::Vector3d& fallback) const {
    return has(key) ? vector3_in(key, range) : fallback;
}

}  // namespace deltaseek::yaml
