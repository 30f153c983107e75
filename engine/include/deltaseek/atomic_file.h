#pragma once

#include <string>

namespace deltaseek {

// Writes `content` to `path` through a temporary file in the same folder and a
// rename, so a reader never sees half a file and a failed run leaves nothing.
// Throws InputError naming the path when the folder is missing or not writable.
void write_file_atomically(const std::string& path, const std::string& content);

}  // namespace deltaseek
