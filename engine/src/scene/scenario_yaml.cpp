#include <unordered_map>
#include "deltaseek/error.h"

#include "deltaseek/scenario.h"
#include "io/yaml_fields_yaml.h"
#include "scene/element_yaml.h"

namespace deltaseek {
namespace {

ChangeType parse_type(const yaml::Fields& fields) {
    const std::string type = fields.string("type");
    if (type == "unexpected") return ChangeType::kUnexpected;
    if (type == "missing") return ChangeType::kMissing;
    if (type == "displaced") return ChangeType::kDisplaced;
    if (type == "rotated") return ChangeType::kRotated;
    if (type == "resized") return ChangeType::kResized;
    fields.fail_at(fields.required("type"),
                   "unknown change type '" + type +
                       "' (expected unexpected, missing, displaced, rotated or resized)");
}

Change parse_change(const yaml::Fields& item, const Scene& nominal) {
    Change change;
    change.id = item.string("id");
    const yaml::Fields fields(item.file(), item.node(), "change " + quote_value(change.id));
    change.line = fields.line();
    change.type = parse_type(fields);
    change.observability_class = fields.string_or("class", "");
    change.severity = fields.number_in_or("severity", yaml::kUnit, 0.0);
    if (change.type == ChangeType::kUnexpected) {
        change.element = parse_element(fields.map("element"));
        change.target = change.element->id;
        if (nominal.find(change.target) != nullptr) {
            fields.fail("unexpected element id '" + change.target +
                        "' is already in the nominal scene");
        }
        return change;
    }
    change.target = fields.string("target");
    if (nominal.find(change.target) == nullptr) {
        fields.fail_at(
            fields.required("target"),
            "target '" + change.target + "' is not an element of " +
                (nominal.path.empty() ? std::string("the nominal scene") : nominal.path));
    }
    const Element& target = *nominal.find(change.target);
    switch (change.type) {
        case ChangeType::kDisplaced: {
            change.translation = fields.vector3_in("translation", yaml::kCoordinate);
            const Eigen::Vector3d moved = target.pose.xyz + change.translation;
            if (moved.cwiseAbs().maxCoeff() > yaml::kCoordinate.hi) {
                fields.fail_at(
                    fields.required("translation"),
                    "moves '" + change.target + "' beyond 1e6 m from the origin");
            }
            break;
        }
        case ChangeType::kRotated:
            change.rotation = fields.vector3_in("rotation", yaml::kAngle);
            break;
        case ChangeType::kResized: {
            change.scale_factors = fields.vector3("scale_factors");
            if ((change.scale_factors.array() <= 0.0).any()) {
                fields.fail_at(fields.required("scale_factors"),
                               "scale_factors must be 3 numbers > 0");
            }
            // The resized element must stay within the sizes a manifest accepts.
            const Eigen::Vector3d size =
                target.box_size().cwiseProduct(change.scale_factors);
            if (size.minCoeff() < yaml::kLength.lo ||
                size.maxCoeff() > yaml::kLength.hi) {
                fields.fail_at(fields.required("scale_factors"),
                               "scale_factors make '" + change.target +
                                   "' smaller than 1e-6 m or larger than 1e6 m");
            }
            break;
        }
        case ChangeType::kMissing:
        case ChangeType::kUnexpected:
            break;
    }
    return change;
}

}  // namespace

Scenario load_scenario(const std::string& path, const Scene& nominal) {
    const yaml::Fields root(path, yaml::load_file(path), "");
    root.schema_version(/*required=*/false);  // optional in a scenario: absent reads as 1
    Scenario scenario;
    scenario.path = path;
    const yaml::Fields header = root.map("scenario");
    scenario.id = header.string("id");
    scenario.seed = header.integer_or("seed", 0);
    scenario.description = header.string_or("description", "");
    if (header.has("density"))
        scenario.density = header.number_in("density", yaml::Range{0.0, 1.0, ""});
    if (header.has("unexpected_rate")) {
        scenario.unexpected_rate =
            header.number_in("unexpected_rate", yaml::Range{0.0, 1e3, ""});
    }
    std::unordered_map<std::string, std::string> change_on_element;
    std::unordered_map<std::string, int> change_ids;
    for (const yaml::Fields& item : root.list_of_maps("deviations")) {
        Change change = parse_change(item, nominal);
        if (!change_ids.emplace(change.id, change.line).second) {
            item.fail("duplicate change id " + quote_value(change.id));
        }
        if (const auto [it, inserted] =
                change_on_element.emplace(change.target, change.id);
            !inserted) {
            item.fail("change '" + change.id + "': element '" + change.target +
                      "' already has change '" + it->second +
                      "' (one change per element)");
        }
        scenario.changes.push_back(std::move(change));
    }
    return scenario;
}

}  // namespace deltaseek
