#include "deltaseek/scene_bundle.h"

#include "io/enum_names.h"

namespace deltaseek {

const char* to_string(SourceRole role) {
    switch (role) {
        case SourceRole::kScene:
            return "scene";
        case SourceRole::kManifest:
            return "manifest";
        case SourceRole::kScenario:
            return "scenario";
    }
    return "unknown";
}

template <>
SourceRole from_string<SourceRole>(std::string_view text) {
    return enum_from_string(
        "SourceRole", text,
        {SourceRole::kScene, SourceRole::kManifest, SourceRole::kScenario});
}

}  // namespace deltaseek
