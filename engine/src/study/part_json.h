#pragma once

// What the part files of sharded runs (sweep_parts.h, comparison_part.h) share: reading
// their JSON with one-line errors that name the file and the field, the provenance, and
// the checks that put the parts of shards 1..N in order.
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "deltaseek/provenance.h"
#include "study/part_file.h"

namespace deltaseek::part_json {

using json = nlohmann::ordered_json;

// Reads fields of one part file, naming the file and the field in every error.
class PartReader {
  public:
    explicit PartReader(std::string path) : path_(std::move(path)) {}

    [[noreturn]] void fail(const std::string& message) const;
    const json& field(const json& object, const char* key,
                      const std::string& where) const;
    std::string text(const json& object, const char* key, const std::string& where) const;
    // A whole number >= 0 that fits int64.
    std::int64_t whole(const json& value, const std::string& name) const;
    std::int64_t whole(const json& object, const char* key,
                       const std::string& where) const;
    // Any finite number.
    double number(const json& object, const char* key, const std::string& where) const;
    const json& array(const json& object, const char* key,
                      const std::string& where) const;
    const std::string& path() const { return path_; }

  private:
    std::string path_;
};

json option_json(const OptionValue& value);
// {"command", "files": [{"role", "path", "sha256"}], "options": {...}}.
json provenance_json(const Provenance& provenance);
Provenance read_provenance(const PartReader& reader, const json& doc);

// A part file's first fields: "schema_version": `version`, "kind": `format`, shard (K
// from 1), content hash and
// the build that wrote it (a sweep adds its backend, and each its provenance).
json part_header_json(const char* format, int version, const PartHeader& header);

// Reads them and the provenance from `doc`, which must say "kind": `format` and
// "schema_version": `version`, or as deltaseek 0.2 wrote, "format" and "version" (the
// backend is the caller's); `kind` ("sweep", "compare")
// names the part in the errors, `command` how to write one.
PartHeader read_part_header(const PartReader& reader, const json& doc, const char* format,
                            std::int64_t version, const std::string& kind,
                            const std::string& command);

// The file's bytes; InputError when it cannot be read.
std::string read_text(const std::string& path);
// The JSON of `text`; InputError "PATH:LINE: truncated (or malformed) JSON at column C:
// ..." otherwise.
json parse(const std::string& path, const std::string& text);

// SHA-256 of the canonical text of a part's results-changing inputs (docs/sweep.md).
std::string content_hash(const std::string& format, int version,
                         const Provenance& provenance, const std::string& backend,
                         int shard_count);

// What differs between the inputs of two parts: "the scenario file F (sha256 .. vs
// ..)", "option spacing (0.25 vs 0.5)", "the backend (scalar vs embree)".
std::string differences(const Provenance& a, const std::string& backend_a,
                        const Provenance& b, const std::string& backend_b);

// "part K of N".
std::string part_name(const PartHeader& part);

// file_of_shard[k]: the part (index into heads) of shard k. One line InputError for a
// part of another deltaseek build, different shard counts or content hashes, a
// duplicated or a missing part.
std::vector<std::size_t> order_parts(const std::vector<std::string>& paths,
                                     const std::vector<const PartHeader*>& heads);

}  // namespace deltaseek::part_json
