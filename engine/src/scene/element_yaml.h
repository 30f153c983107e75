#pragma once

#include "deltaseek/scene.h"
#include "io/yaml_fields_yaml.h"

namespace deltaseek {

// One element map of a manifest or of an `unexpected` change. A mesh file is
// resolved relative to the folder of the YAML file the element is in.
Element parse_element(const yaml::Fields& fields);

}  // namespace deltaseek
