#pragma once

// Shards of a planner comparison (`deltaseek compare --shard K/N`: share K of the
// seeds) and their merge (`deltaseek merge`): the part file holds every run of its
// seeds exactly, and the merge summarises the runs of all seeds as the unsharded
// comparison does (docs/compare.md, "Shards and merge"). CLI plumbing, not installed.
#include <string>
#include <vector>

#include "deltaseek/comparison.h"
#include "study/part_file.h"

namespace deltaseek {

inline constexpr const char* kComparisonPartFormat = "deltaseek compare part";
inline constexpr int kComparisonPartVersion = 1;

// content_hash is comparison_content_hash(); the provenance holds command "compare",
// the input files and every option that changes results; no backend.
struct ComparisonPartFile : PartHeader {
    std::vector<int> seeds;  // of the whole comparison
    int ties = 0;            // random tie orders per run (0: index order only)
    // This share's seeds (result.seeds), runs and tie runs; no summary.
    ComparisonResult result;
};

// The content hash of sweep_parts.h's canonical text, for compare parts.
std::string comparison_content_hash(const Provenance& provenance, int shard_count);

std::string comparison_part_json(const ComparisonPartFile& part);

// Reads and checks one compare part: InputError as read_sweep_part.
ComparisonPartFile parse_comparison_part(const std::string& path,
                                         const std::string& text);

// The comparison of all seeds, summarised (summarize_comparison), from the parts of
// shards 1..N in any order: InputError for parts of another build, shard count or
// content hash, a duplicated or missing part, or seeds that do not follow.
ComparisonResult merge_comparison_parts(const std::vector<std::string>& paths,
                                        const std::vector<ComparisonPartFile>& parts);

}  // namespace deltaseek
