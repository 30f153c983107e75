#pragma once

#include <string>

#include "deltaseek/scene.h"

namespace deltaseek {

// Reads a scene manifest (`schema_version: 1`, docs/model.md §2). Throws
// InputError "FILE:LINE: what" for a missing file, YAML syntax, a missing or
// wrongly typed field, a non-finite number, a size <= 0, a duplicate id or an
// unknown schema_version. Mesh geometry files are resolved against the
// manifest's folder.
Scene load_manifest(const std::string& path);

}  // namespace deltaseek
