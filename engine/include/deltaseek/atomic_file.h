#pragma once

#include <string>
#include <utility>
#include <vector>

namespace deltaseek {

// Writes `content` to `path` through a temporary file in the same folder and a
// rename, so a reader never sees half a file and a failed run leaves nothing.
// Throws InputError naming the path when the folder is missing or not writable.
void write_file_atomically(const std::string& path, const std::string& content);

// Named file contents, written together into one folder.
using FileSet = std::vector<std::pair<std::string, std::string>>;

// Writes every file into a fresh temporary folder beside `dir`, then swaps it into
// place (an existing `dir` is replaced as a whole), so a failed run leaves `dir` as
// it was. Throws InputError when the parent folder is missing or not writable.
void write_folder_atomically(const std::string& dir, const FileSet& files);

}  // namespace deltaseek
