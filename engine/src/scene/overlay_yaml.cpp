#include "deltaseek/ifc_import.h"
#include "io/yaml_fields_yaml.h"
#include "scene/element_yaml.h"

namespace deltaseek {

std::vector<Element> load_overlay(const std::string& path) {
    const yaml::Fields root(path, yaml::load_file(path), "overlay");
    std::vector<Element> elements;
    for (const yaml::Fields& item : root.list_of_maps("elements")) {
        elements.push_back(parse_element(item));
    }
    return elements;
}

}  // namespace deltaseek
