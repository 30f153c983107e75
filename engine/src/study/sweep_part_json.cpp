// The sweep part file: writing it, reading it back exactly, and its content hash.
#include <algorithm>
#include <fstream>
#include <limits>
#include <sstream>
#include <variant>

#include <nlohmann/json.hpp>

#include "deltaseek/error.h"
#include "deltaseek/sweep_parts.h"

namespace deltaseek {

using json = nlohmann::ordered_json;

namespace {

json option_json(const OptionValue& value) {
    return std::visit([](const auto& v) { return json(v); }, value);
}

json stats_json(const VisibilityStats& stats) {
    return {{"candidate_samples", stats.candidate_samples},
            {"surviving_samples", stats.surviving_samples},
            {"rays", stats.rays},
            {"rejected_targets", stats.rejected_targets}};
}

// Reads fields of one part file, naming the file and the field in every error.
class PartReader {
  public:
    explicit PartReader(std::string path) : path_(std::move(path)) {}

    [[noreturn]] void fail(const std::string& message) const {
        throw InputError(path_, message);
    }

    const json& field(const json& object, const char* key,
                      const std::string& where) const {
        if (!object.is_object()) fail(where_of(where) + "must be an object");
        const auto found = object.find(key);
        if (found == object.end()) fail("'" + where + key + "' is missing");
        return *found;
    }

    std::string text(const json& object, const char* key,
                     const std::string& where) const {
        const json& value = field(object, key, where);
        if (!value.is_string()) fail("'" + where + key + "' must be a string");
        return value.get<std::string>();
    }

    std::int64_t whole(const json& value, const std::string& name) const {
        if (value.is_number_unsigned() &&
            value.get<std::uint64_t>() >
                static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())) {
            fail("'" + name + "' is out of range");
        }
        if (!value.is_number_integer() || value.get<std::int64_t>() < 0) {
            fail("'" + name + "' must be a whole number >= 0");
        }
        return value.get<std::int64_t>();
    }

    std::int64_t whole(const json& object, const char* key,
                       const std::string& where) const {
        return whole(field(object, key, where), where + key);
    }

    const json& array(const json& object, const char* key,
                      const std::string& where) const {
        const json& value = field(object, key, where);
        if (!value.is_array()) fail("'" + where + key + "' must be an array");
        return value;
    }

  private:
    static std::string where_of(const std::string& where) {
        return where.empty() ? std::string("the file ") : "'" + where + "' ";
    }
    std::string path_;
};

OptionValue option_of(const PartReader& reader, const json& value,
                      const std::string& name) {
    if (value.is_boolean()) return value.get<bool>();
    if (value.is_number_integer()) return reader.whole(value, name);
    if (value.is_number_float()) return value.get<double>();
    if (value.is_string()) return value.get<std::string>();
    if (value.is_array()) {
        std::vector<double> numbers;
        for (const json& x : value) {
            if (!x.is_number()) reader.fail("'" + name + "' must hold numbers");
            numbers.push_back(x.get<double>());
        }
        return numbers;
    }
    reader.fail("'" + name + "' must be a boolean, number, string or list of numbers");
}

Provenance provenance_of(const PartReader& reader, const json& doc) {
    const json& node = reader.field(doc, "provenance", "");
    Provenance provenance;
    provenance.command = reader.text(node, "command", "provenance.");
    const json& files = reader.array(node, "files", "provenance.");
    for (std::size_t i = 0; i < files.size(); ++i) {
        const std::string where = "provenance.files[" + std::to_string(i) + "].";
        provenance.inputs.push_back({reader.text(files[i], "role", where),
                                     reader.text(files[i], "path", where),
                                     reader.text(files[i], "sha256", where)});
    }
    const json& options = reader.field(node, "options", "provenance.");
    if (!options.is_object()) reader.fail("'provenance.options' must be an object");
    for (const auto& [name, value] : options.items())
        provenance.add_option(name,
                              option_of(reader, value, "provenance.options." + name));
    return provenance;
}

SweepPart sweep_part_of(const PartReader& reader, const json& node,
                        const std::string& where, std::size_t changes,
                        std::int64_t& base_poses) {
    SweepPart part;
    const std::string sensor = reader.text(node, "sensor", where);
    if (sensor == "chassis") {
        part.sensor = Sensor::kChassis;
    } else if (sensor == "wrist") {
        part.sensor = Sensor::kWrist;
    } else {
        reader.fail("'" + where + "sensor' must be chassis or wrist, got '" + sensor +
                    "'");
    }
    base_poses = reader.whole(node, "base_poses", where);
    part.first_base = reader.whole(node, "first_base", where);
    part.end_base = reader.whole(node, "end_base", where);
    if (part.first_base > part.end_base || part.end_base > base_poses) {
        reader.fail(
            "'" + where + "first_base' and 'end_base' must satisfy first_base <= " +
            "end_base <= base_poses, got " + std::to_string(part.first_base) + ", " +
            std::to_string(part.end_base) + " of " + std::to_string(base_poses));
    }
    part.poses = reader.whole(node, "poses", where);
    const json& admissible = reader.array(node, "admissible", where);
    const json& best = reader.array(node, "best", where);
    if (admissible.size() != changes || best.size() != changes) {
        reader.fail("'" + where + "admissible' and 'best' need one entry per change (" +
                    std::to_string(changes) + "), got " +
                    std::to_string(admissible.size()) + " and " +
                    std::to_string(best.size()));
    }
    for (std::size_t c = 0; c < changes; ++c) {
        const std::string at = where + "admissible[" + std::to_string(c) + "]";
        part.admissible.push_back(reader.whole(admissible[c], at));
        if (part.admissible.back() > part.poses)
            reader.fail("'" + at + "' exceeds 'poses'");
        const std::string b = where + "best[" + std::to_string(c) + "].";
        const std::int64_t visible = reader.whole(best[c], "visible", b);
        const std::int64_t total = reader.whole(best[c], "total", b);
        if (visible > total || total > std::numeric_limits<int>::max()) {
            reader.fail("'" + b + "visible' must be at most 'total' (" +
                        std::to_string(visible) + " of " + std::to_string(total) + ")");
        }
        part.best.push_back({static_cast<int>(visible), static_cast<int>(total)});
    }
    const std::string s = where + "stats.";
    const json& stats = reader.field(node, "stats", where);
    part.stats.candidate_samples = reader.whole(stats, "candidate_samples", s);
    part.stats.surviving_samples = reader.whole(stats, "surviving_samples", s);
    part.stats.rays = reader.whole(stats, "rays", s);
    part.stats.rejected_targets = reader.whole(stats, "rejected_targets", s);
    return part;
}

// The line and column (1-based) of byte `byte` (1-based, nlohmann's count) of `text`.
std::pair<int, int> line_and_column(const std::string& text, std::size_t byte) {
    int line = 1, column = 1;
    const std::size_t end = std::min(text.size(), byte == 0 ? 0 : byte - 1);
    for (std::size_t i = 0; i < end; ++i) {
        if (text[i] == '\n') {
            ++line;
            column = 1;
        } else {
            ++column;
        }
    }
    return {line, column};
}

json parse_json(const std::string& path, const std::string& text) {
    try {
        return json::parse(text);
    } catch (const json::parse_error& e) {
        // nlohmann's what() reads "[json.exception.parse_error.101] parse error at line
        // L, column C: DETAIL": keep DETAIL, and say where as FILE:LINE.
        std::string detail = e.what();
        const std::size_t colon = detail.find(": ", detail.find("parse error"));
        if (colon != std::string::npos) detail = detail.substr(colon + 2);
        const auto [line, column] = line_and_column(text, e.byte);
        const bool at_end = e.byte >= text.size();
        throw InputError(path, line,
                         std::string(at_end ? "truncated" : "malformed") +
                             " JSON at column " + std::to_string(column) + ": " + detail);
    }
}

}  // namespace

std::string sweep_content_hash(const Provenance& provenance, const std::string& backend,
                               int shard_count) {
    std::string text = std::string(kSweepPartFormat) + " " +
                       std::to_string(kSweepPartVersion) + "\n" + "shards " +
                       std::to_string(shard_count) + "\n" + "backend " + backend + "\n" +
                       "command " + provenance.command + "\n";
    for (const InputFile& file : provenance.inputs)
        text += "file " + file.role + " " + file.sha256 + "\n";
    for (const auto& [name, value] : provenance.options)
        text += "option " + name + " " + option_json(value).dump() + "\n";
    return sha256_of(text);
}

std::string sweep_part_json(const SweepPartFile& part) {
    json doc;
    doc["format"] = kSweepPartFormat;
    doc["version"] = kSweepPartVersion;
    doc["shard"] = {{"index", part.share.index + 1}, {"count", part.share.count}};
    doc["content_hash"] = part.content_hash;
    doc["deltaseek"] = {{"version", part.deltaseek_version},
                        {"commit", part.deltaseek_commit}};
    doc["backend"] = part.backend;
    json files = json::array();
    for (const InputFile& file : part.provenance.inputs)
        files.push_back(
            {{"role", file.role}, {"path", file.path}, {"sha256", file.sha256}});
    json options = json::object();
    for (const auto& [name, value] : part.provenance.options)
        options[name] = option_json(value);
    doc["provenance"] = {{"command", part.provenance.command},
                         {"files", std::move(files)},
                         {"options", std::move(options)}};
    json changes = json::array();
    for (const ChangeLabel& c : part.changes)
        changes.push_back(
            {{"id", c.id}, {"class", c.observability_class}, {"type", c.type}});
    doc["changes"] = std::move(changes);
    doc["seconds"] = part.seconds;
    json embodiments = json::array();
    for (std::size_t e = 0; e < part.parts.size(); ++e) {
        const SweepPart& p = part.parts[e];
        json best = json::array();
        for (const BestVisibility& b : p.best)
            best.push_back({{"visible", b.visible}, {"total", b.total}});
        embodiments.push_back({{"sensor", to_string(p.sensor)},
                               {"base_poses", part.base_poses[e]},
                               {"first_base", p.first_base},
                               {"end_base", p.end_base},
                               {"poses", p.poses},
                               {"admissible", p.admissible},
                               {"best", std::move(best)},
                               {"stats", stats_json(p.stats)}});
    }
    doc["embodiments"] = std::move(embodiments);
    return doc.dump(2) + "\n";
}

std::string part_format_of(const std::string& path, const std::string& text) {
    const json doc = parse_json(path, text);
    if (!doc.is_object()) return "";
    const auto format = doc.find("format");
    return format != doc.end() && format->is_string() ? format->get<std::string>() : "";
}

SweepPartFile parse_sweep_part(const std::string& path, const std::string& text) {
    const json doc = parse_json(path, text);
    const PartReader reader(path);
    const auto format = doc.is_object() ? doc.find("format") : doc.end();
    if (format == doc.end() || *format != kSweepPartFormat) {
        reader.fail(std::string("not a sweep part (no \"format\": \"") +
                    kSweepPartFormat + "\"; write one with deltaseek sweep --shard K/N)");
    }
    const std::int64_t version = reader.whole(doc, "version", "");
    if (version != kSweepPartVersion) {
        reader.fail("sweep part version " + std::to_string(version) +
                    ", this deltaseek reads version " +
                    std::to_string(kSweepPartVersion));
    }
    SweepPartFile part;
    const json& shard = reader.field(doc, "shard", "");
    const std::int64_t index = reader.whole(shard, "index", "shard.");
    const std::int64_t count = reader.whole(shard, "count", "shard.");
    if (count < 1 || index < 1 || index > count ||
        count > std::numeric_limits<int>::max()) {
        reader.fail("'shard' must be K of N with 1 <= K <= N, got " +
                    std::to_string(index) + " of " + std::to_string(count));
    }
    part.share = {static_cast<int>(index - 1), static_cast<int>(count)};
    part.content_hash = reader.text(doc, "content_hash", "");
    const json& build = reader.field(doc, "deltaseek", "");
    part.deltaseek_version = reader.text(build, "version", "deltaseek.");
    part.deltaseek_commit = reader.text(build, "commit", "deltaseek.");
    part.backend = reader.text(doc, "backend", "");
    part.provenance = provenance_of(reader, doc);
    const json& changes = reader.array(doc, "changes", "");
    for (std::size_t i = 0; i < changes.size(); ++i) {
        const std::string where = "changes[" + std::to_string(i) + "].";
        part.changes.push_back({reader.text(changes[i], "id", where),
                                reader.text(changes[i], "class", where),
                                reader.text(changes[i], "type", where)});
    }
    const json& seconds = reader.field(doc, "seconds", "");
    if (!seconds.is_number() || !(seconds.get<double>() >= 0.0))
        reader.fail("'seconds' must be a number >= 0");
    part.seconds = seconds.get<double>();
    const json& embodiments = reader.array(doc, "embodiments", "");
    if (embodiments.empty()) reader.fail("'embodiments' is empty");
    for (std::size_t e = 0; e < embodiments.size(); ++e) {
        std::int64_t base_poses = 0;
        part.parts.push_back(sweep_part_of(reader, embodiments[e],
                                           "embodiments[" + std::to_string(e) + "].",
                                           part.changes.size(), base_poses));
        part.base_poses.push_back(base_poses);
    }
    if (part.content_hash !=
        sweep_content_hash(part.provenance, part.backend, part.share.count))
        reader.fail("'content_hash' does not match the inputs and options it lists");
    return part;
}

SweepPartFile read_sweep_part(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path, "cannot open for reading");
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) throw InputError(path, "read error");
    return parse_sweep_part(path, text.str());
}

}  // namespace deltaseek
