#pragma once

// Shards of a sweep (`deltaseek sweep --shard K/N`) and their merge (`deltaseek merge`):
// the part file one shard writes, its content hash, and the checks and exact sums that
// turn the parts of shards 1..N back into the result of the unsharded sweep
// (docs/sweep.md, "Shards and merge"; docs/schemas/sweep-part.schema.json). CLI plumbing,
// not installed: the library's own sources, the CLI and the tests include it.
#include <cstdint>
#include <string>
#include <vector>

#include "deltaseek/provenance.h"
#include "deltaseek/reports.h"
#include "deltaseek/scenario.h"
#include "deltaseek/tiled_sweep.h"
#include "study/part_file.h"

namespace deltaseek {

inline constexpr const char* kSweepPartFormat = "deltaseek sweep part";
inline constexpr int kSweepPartVersion = 1;

// ChangeLabel and change_labels() are public, in deltaseek/reports.h (sweep_json).

// One shard's exact result, as its part file holds it.
// content_hash is sweep_content_hash() of the header's provenance and backend.
struct SweepPartFile : PartHeader {
    std::vector<ChangeLabel> changes;
    double seconds = 0.0;                  // this shard's sweep time
    std::vector<std::int64_t> base_poses;  // per embodiment, all of its base poses
    std::vector<SweepPart> parts;          // per embodiment, this shard's range
};

// SHA-256 of a canonical text of what changes a sweep's results: the part format and
// its version, the shard count, the backend, the command, each input file's role and
// SHA-256 (not its path: the same files elsewhere give the same hash) and the
// provenance's options with their values. Not the shard index, threads or outputs.
std::string sweep_content_hash(const Provenance& provenance, const std::string& backend,
                               int shard_count);

// The part file (JSON, two-space indented, integers as integers, doubles round-trip).
std::string sweep_part_json(const SweepPartFile& part);

// Reads and checks one part file: InputError "PATH:LINE: ..." for malformed JSON,
// "PATH: ..." for a file that is not a sweep part, of another version, or whose fields
// are missing, of the wrong type or inconsistent (counts, ranges, hash).
SweepPartFile read_sweep_part(const std::string& path);
// The bytes of a part file; InputError "PATH: cannot open for reading" otherwise.
std::string read_text_file(const std::string& path);
SweepPartFile parse_sweep_part(const std::string& path, const std::string& text);

// The "kind" of a JSON part file ("format" in deltaseek 0.2's), "" when it has none
// (InputError when it is not JSON), so that `deltaseek merge` can tell the kinds of parts
// apart.
std::string part_format_of(const std::string& path, const std::string& text);

// What the unsharded sweep would have computed.
struct MergedSweep {
    Provenance provenance;  // the lowest shard's (its paths)
    std::vector<ChangeLabel> changes;
    std::vector<SweepPart> parts;  // per embodiment, every base pose
    double seconds = 0.0;          // the sum of the shards' times, in shard order
};

// Merges the parts of shards 1..N, given in any order (paths[i] names parts[i] in
// messages). One line InputError for parts of another deltaseek build than this one,
// of different shard counts or content hashes (naming the inputs that differ), a
// duplicated or missing shard, and ranges that overlap or leave a gap.
MergedSweep merge_sweep_parts(const std::vector<std::string>& paths,
                              const std::vector<SweepPartFile>& parts);

}  // namespace deltaseek
