#pragma once

#include <string>
#include <utility>
#include <vector>

namespace deltaseek {

// Named file contents, written together into one folder: what the report writers
// (study_files, comparison_files, replay_files) and the SDF world's meshes give. Names
// are relative paths ("study.json", "meshes/wall.ply") without "..". The library returns
// them and writes nothing; the CLI writes them into a folder atomically.
using FileSet = std::vector<std::pair<std::string, std::string>>;

}  // namespace deltaseek
