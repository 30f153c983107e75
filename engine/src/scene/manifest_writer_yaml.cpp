#include "deltaseek/manifest_writer.h"

#include <yaml-cpp/yaml.h>

#include "io/atomic_file.h"
#include "scene/scene_emit_yaml.h"

namespace deltaseek {

std::string manifest_yaml(const Scene& scene) {
    using yaml_emit::manifest_number;
    YAML::Emitter out;
    out.SetBoolFormat(YAML::TrueFalseBool);
    out.SetIndent(2);
    out << YAML::BeginMap;
    out << YAML::Key << "schema_version" << YAML::Value << scene.schema_version;
    out << YAML::Key << "source" << YAML::Value;
    yaml_emit::emit_source(out, scene.source, manifest_number);
    out << YAML::Key << "world" << YAML::Value << YAML::BeginMap;
    yaml_emit::emit_text(out, "name", scene.world_name);
    yaml_emit::emit_text(out, "frame_id", scene.frame_id);
    out << YAML::Key << "gravity" << YAML::Value;
    yaml_emit::emit_vector(out, scene.gravity, manifest_number);
    out << YAML::EndMap;
    out << YAML::Key << "elements" << YAML::Value << YAML::BeginSeq;
    for (const Element& e : scene.elements)
        yaml_emit::emit_element(out, e, manifest_number);
    out << YAML::EndSeq;
    out << YAML::EndMap;
    return std::string(out.c_str()) + "\n";
}

void write_manifest(const Scene& scene, const std::string& path) {
    write_file_atomically(path, manifest_yaml(scene));
}

}  // namespace deltaseek
