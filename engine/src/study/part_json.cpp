#include "study/part_json.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <variant>

#include "deltaseek/error.h"
#include "io/build_info.h"

namespace deltaseek::part_json {
namespace {

OptionValue option_of(const PartReader& reader, const json& value,
                      const std::string& name) {
    if (value.is_boolean()) return value.get<bool>();
    if (value.is_number_unsigned()) return reader.whole(value, name);  // fits int64
    if (value.is_number_integer()) return value.get<std::int64_t>();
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

std::string roles_of(const Provenance& provenance) {
    std::string roles;
    for (const InputFile& file : provenance.inputs)
        roles += (roles.empty() ? "" : ", ") + file.role;
    return roles;
}

std::string short_hash(const std::string& sha256) { return sha256.substr(0, 12); }

}  // namespace

std::string part_name(const PartHeader& part) {
    return "part " + std::to_string(part.share.index + 1) + " of " +
           std::to_string(part.share.count);
}

void PartReader::fail(const std::string& message) const {
    throw InputError(path_, message);
}

const json& PartReader::field(const json& object, const char* key,
                              const std::string& where) const {
    if (!object.is_object())
        fail((where.empty() ? std::string("the file") : "'" + where + "'") +
             " must be an object");
    const auto found = object.find(key);
    if (found == object.end()) fail("'" + where + key + "' is missing");
    return *found;
}

std::string PartReader::text(const json& object, const char* key,
                             const std::string& where) const {
    const json& value = field(object, key, where);
    if (!value.is_string()) fail("'" + where + key + "' must be a string");
    return value.get<std::string>();
}

std::int64_t PartReader::whole(const json& value, const std::string& name) const {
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

std::int64_t PartReader::whole(const json& object, const char* key,
                               const std::string& where) const {
    return whole(field(object, key, where), where + key);
}

double PartReader::number(const json& object, const char* key,
                          const std::string& where) const {
    const json& value = field(object, key, where);
    if (!value.is_number() || !std::isfinite(value.get<double>()))
        fail("'" + where + key + "' must be a finite number");
    return value.get<double>();
}

const json& PartReader::array(const json& object, const char* key,
                              const std::string& where) const {
    const json& value = field(object, key, where);
    if (!value.is_array()) fail("'" + where + key + "' must be an array");
    return value;
}

json option_json(const OptionValue& value) {
    return std::visit([](const auto& v) { return json(v); }, value);
}

json provenance_json(const Provenance& provenance) {
    json files = json::array();
    for (const InputFile& file : provenance.inputs)
        files.push_back(
            {{"role", file.role}, {"path", file.path}, {"sha256", file.sha256}});
    json options = json::object();
    for (const auto& [name, value] : provenance.options)
        options[name] = option_json(value);
    return {{"command", provenance.command},
            {"files", std::move(files)},
            {"options", std::move(options)}};
}

Provenance read_provenance(const PartReader& reader, const json& doc) {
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

json part_header_json(const char* format, int version, const PartHeader& header) {
    json doc;
    doc["schema_version"] = version;
    doc["kind"] = format;
    doc["shard"] = {{"index", header.share.index + 1}, {"count", header.share.count}};
    doc["content_hash"] = header.content_hash;
    doc["deltaseek"] = {{"version", header.deltaseek_version},
                        {"commit", header.deltaseek_commit}};
    return doc;
}

PartHeader read_part_header(const PartReader& reader, const json& doc, const char* format,
                            std::int64_t version, const std::string& kind,
                            const std::string& command) {
    // "kind" and "schema_version"; the parts of deltaseek 0.2 said "format" and
    // "version", with the same content, and are read as well.
    const bool is_object = doc.is_object();
    const bool legacy = is_object && !doc.contains("kind") && doc.contains("format");
    const char* const kind_key = legacy ? "format" : "kind";
    const char* const version_key = legacy ? "version" : "schema_version";
    const auto found = is_object ? doc.find(kind_key) : doc.end();
    if (found == doc.end() || *found != format) {
        reader.fail("not a " + kind + " part (no \"kind\": \"" + format +
                    "\"; write one with " + command + " --shard K/N)");
    }
    const std::int64_t read_version = reader.whole(doc, version_key, "");
    if (read_version != version) {
        reader.fail(kind + " part schema_version " + std::to_string(read_version) +
                    ", this deltaseek reads schema_version " + std::to_string(version));
    }
    PartHeader head;
    const json& shard = reader.field(doc, "shard", "");
    const std::int64_t index = reader.whole(shard, "index", "shard.");
    const std::int64_t count = reader.whole(shard, "count", "shard.");
    if (count < 1 || index < 1 || index > count ||
        count > std::numeric_limits<int>::max()) {
        reader.fail("'shard' must be K of N with 1 <= K <= N, got " +
                    std::to_string(index) + " of " + std::to_string(count));
    }
    head.share = {static_cast<int>(index - 1), static_cast<int>(count)};
    head.content_hash = reader.text(doc, "content_hash", "");
    const json& build = reader.field(doc, "deltaseek", "");
    head.deltaseek_version = reader.text(build, "version", "deltaseek.");
    head.deltaseek_commit = reader.text(build, "commit", "deltaseek.");
    head.provenance = read_provenance(reader, doc);
    return head;
}

std::string read_text(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path, "cannot open for reading");
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) throw InputError(path, "read error");
    return text.str();
}

json parse(const std::string& path, const std::string& text) {
    return parse_json(path, text);
}

std::string content_hash(const std::string& format, int version,
                         const Provenance& provenance, const std::string& backend,
                         int shard_count) {
    std::string text = format + " " + std::to_string(version) + "\n" + "shards " +
                       std::to_string(shard_count) + "\n" + "backend " + backend + "\n" +
                       "command " + provenance.command + "\n";
    for (const InputFile& file : provenance.inputs)
        text += "file " + file.role + " " + file.sha256 + "\n";
    for (const auto& [name, value] : provenance.options)
        text += "option " + name + " " + option_json(value).dump() + "\n";
    return sha256_of(text);
}

std::string differences(const Provenance& a, const std::string& backend_a,
                        const Provenance& b, const std::string& backend_b) {
    std::vector<std::string> found;
    if (backend_a != backend_b)
        found.push_back("the backend (" + backend_b + " vs " + backend_a + ")");
    if (a.command != b.command)
        found.push_back("the command (" + b.command + " vs " + a.command + ")");
    const auto& fa = a.inputs;
    const auto& fb = b.inputs;
    bool same_roles = fa.size() == fb.size();
    for (std::size_t i = 0; same_roles && i < fa.size(); ++i)
        same_roles = fa[i].role == fb[i].role;
    if (!same_roles) {
        found.push_back("the input files (" + roles_of(b) + " vs " + roles_of(a) + ")");
    } else {
        for (std::size_t i = 0; i < fa.size(); ++i) {
            if (fa[i].sha256 == fb[i].sha256) continue;
            found.push_back("the " + fb[i].role + " file " + fb[i].path + " (sha256 " +
                            short_hash(fb[i].sha256) + " vs " + short_hash(fa[i].sha256) +
                            ")");
        }
    }
    std::map<std::string, std::string> options_a;
    for (const auto& [name, value] : a.options)
        options_a[name] = option_json(value).dump();
    for (const auto& [name, value] : b.options) {
        const auto other = options_a.find(name);
        const std::string text = option_json(value).dump();
        if (other == options_a.end()) {
            found.push_back("option " + name + " (" + text + " vs none)");
            continue;
        }
        if (other->second != text)
            found.push_back("option " + name + " (" + text + " vs " + other->second +
                            ")");
        options_a.erase(other);
    }
    for (const auto& [name, text] : options_a)
        found.push_back("option " + name + " (none vs " + text + ")");
    std::string text;
    for (const std::string& f : found) text += (text.empty() ? "" : ", ") + f;
    return text.empty() ? "the order of its options" : text;
}

std::vector<std::size_t> order_parts(const std::vector<std::string>& paths,
                                     const std::vector<const PartHeader*>& heads) {
    if (heads.empty()) throw InputError("deltaseek merge", "no part files given");
    const BuildInfo& build = build_info();
    for (std::size_t i = 0; i < heads.size(); ++i) {
        if (heads[i]->deltaseek_version == build.version &&
            heads[i]->deltaseek_commit == build.commit)
            continue;
        throw InputError(paths[i],
                         "written by deltaseek " + heads[i]->deltaseek_version +
                             " (commit " + heads[i]->deltaseek_commit + "), this is " +
                             build.version + " (commit " + build.commit +
                             "): merge with the deltaseek that wrote the parts");
    }
    // Shard order, whatever the order of the files (a glob's).
    const int count = heads[0]->share.count;
    constexpr std::size_t kNone = static_cast<std::size_t>(-1);
    std::vector<std::size_t> file_of_shard(static_cast<std::size_t>(count), kNone);
    for (std::size_t i = 0; i < heads.size(); ++i) {
        if (heads[i]->share.count != count) {
            throw InputError(paths[i], part_name(*heads[i]) + ", but " + paths[0] +
                                           " is " + part_name(*heads[0]));
        }
        std::size_t& slot =
            file_of_shard[static_cast<std::size_t>(heads[i]->share.index)];
        if (slot != kNone) {
            throw InputError(paths[i], part_name(*heads[i]) + " again (" + paths[slot] +
                                           " is that part too)");
        }
        slot = i;
    }
    const std::size_t first = file_of_shard[0] == kNone ? 0 : file_of_shard[0];
    for (std::size_t i = 0; i < heads.size(); ++i) {
        if (heads[i]->content_hash == heads[first]->content_hash) continue;
        throw InputError(paths[i],
                         "content hash differs from " + paths[first] +
                             "'s: a run of other inputs; differing: " +
                             differences(heads[first]->provenance, heads[first]->backend,
                                         heads[i]->provenance, heads[i]->backend));
    }
    for (int k = 0; k < count; ++k) {
        if (file_of_shard[static_cast<std::size_t>(k)] != kNone) continue;
        throw InputError("deltaseek merge", "part " + std::to_string(k + 1) + " of " +
                                                std::to_string(count) + " is missing");
    }
    return file_of_shard;
}

}  // namespace deltaseek::part_json
