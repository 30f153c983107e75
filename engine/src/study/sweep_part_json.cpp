// The sweep part file: writing it, reading it back exactly, and its content hash.
#include <limits>

#include "deltaseek/error.h"
#include "study/part_json.h"
#include "study/sweep_parts.h"

namespace deltaseek {

using part_json::json;

namespace {

json stats_json(const VisibilityStats& stats) {
    return {{"candidate_samples", stats.candidate_samples},
            {"surviving_samples", stats.surviving_samples},
            {"rays", stats.rays},
            {"rejected_targets", stats.rejected_targets}};
}

SweepPart sweep_part_of(const part_json::PartReader& reader, const json& node,
                        const std::string& where, std::size_t changes,
                        std::int64_t& base_poses) {
    SweepPart part;
    const std::string sensor = reader.text(node, "sensor", where);
    if (sensor == "chassis") {
        part.sensor = Sensor::kChassis;
    } else if (sensor == "wrist") {
        part.sensor = Sensor::kWrist;
    } else {
        reader.fail("'" + where + "sensor' must be chassis or wrist, got '" + sensor +
                    "'");
    }
    base_poses = reader.whole(node, "base_poses", where);
    part.first_base = reader.whole(node, "first_base", where);
    part.end_base = reader.whole(node, "end_base", where);
    if (part.first_base > part.end_base || part.end_base > base_poses) {
        reader.fail(
            "'" + where + "first_base' and 'end_base' must satisfy first_base <= " +
            "end_base <= base_poses, got " + std::to_string(part.first_base) + ", " +
            std::to_string(part.end_base) + " of " + std::to_string(base_poses));
    }
    part.poses = reader.whole(node, "poses", where);
    const json& admissible = reader.array(node, "admissible", where);
    const json& best = reader.array(node, "best", where);
    if (admissible.size() != changes || best.size() != changes) {
        reader.fail("'" + where + "admissible' and 'best' need one entry per change (" +
                    std::to_string(changes) + "), got " +
                    std::to_string(admissible.size()) + " and " +
                    std::to_string(best.size()));
    }
    for (std::size_t c = 0; c < changes; ++c) {
        const std::string at = where + "admissible[" + std::to_string(c) + "]";
        part.admissible.push_back(reader.whole(admissible[c], at));
        if (part.admissible.back() > part.poses)
            reader.fail("'" + at + "' exceeds 'poses'");
        const std::string b = where + "best[" + std::to_string(c) + "].";
        const std::int64_t visible = reader.whole(best[c], "visible", b);
        const std::int64_t total = reader.whole(best[c], "total", b);
        if (visible > total || total > std::numeric_limits<int>::max()) {
            reader.fail("'" + b + "visible' must be at most 'total' (" +
                        std::to_string(visible) + " of " + std::to_string(total) + ")");
        }
        part.best.push_back({static_cast<int>(visible), static_cast<int>(total)});
    }
    const std::string s = where + "stats.";
    const json& stats = reader.field(node, "stats", where);
    part.stats.candidate_samples = reader.whole(stats, "candidate_samples", s);
    part.stats.surviving_samples = reader.whole(stats, "surviving_samples", s);
    part.stats.rays = reader.whole(stats, "rays", s);
    part.stats.rejected_targets = reader.whole(stats, "rejected_targets", s);
    return part;
}

}  // namespace

std::string sweep_content_hash(const Provenance& provenance, const std::string& backend,
                               int shard_count) {
    return part_json::content_hash(kSweepPartFormat, kSweepPartVersion, provenance,
                                   backend, shard_count);
}

std::string sweep_part_json(const SweepPartFile& part) {
    json doc = part_json::part_header_json(kSweepPartFormat, kSweepPartVersion, part);
    doc["backend"] = part.backend;
    doc["provenance"] = part_json::provenance_json(part.provenance);
    json changes = json::array();
    for (const ChangeLabel& c : part.changes)
        changes.push_back(
            {{"id", c.id}, {"class", c.observability_class}, {"type", c.type}});
    doc["changes"] = std::move(changes);
    doc["seconds"] = part.seconds;
    json embodiments = json::array();
    for (std::size_t e = 0; e < part.parts.size(); ++e) {
        const SweepPart& p = part.parts[e];
        json best = json::array();
        for (const BestVisibility& b : p.best)
            best.push_back({{"visible", b.visible}, {"total", b.total}});
        embodiments.push_back({{"sensor", to_string(p.sensor)},
                               {"base_poses", part.base_poses[e]},
                               {"first_base", p.first_base},
                               {"end_base", p.end_base},
                               {"poses", p.poses},
                               {"admissible", p.admissible},
                               {"best", std::move(best)},
                               {"stats", stats_json(p.stats)}});
    }
    doc["embodiments"] = std::move(embodiments);
    return doc.dump(2) + "\n";
}

std::string part_format_of(const std::string& path, const std::string& text) {
    const json doc = part_json::parse(path, text);
    if (!doc.is_object()) return "";
    auto kind = doc.find("kind");
    if (kind == doc.end()) kind = doc.find("format");  // deltaseek 0.2's parts
    return kind != doc.end() && kind->is_string() ? kind->get<std::string>() : "";
}

SweepPartFile parse_sweep_part(const std::string& path, const std::string& text) {
    const json doc = part_json::parse(path, text);
    const part_json::PartReader reader(path);
    SweepPartFile part;
    static_cast<PartHeader&>(part) = part_json::read_part_header(
        reader, doc, kSweepPartFormat, kSweepPartVersion, "sweep", "deltaseek sweep");
    part.backend = reader.text(doc, "backend", "");
    const json& changes = reader.array(doc, "changes", "");
    for (std::size_t i = 0; i < changes.size(); ++i) {
        const std::string where = "changes[" + std::to_string(i) + "].";
        part.changes.push_back({reader.text(changes[i], "id", where),
                                reader.text(changes[i], "class", where),
                                reader.text(changes[i], "type", where)});
    }
    const json& seconds = reader.field(doc, "seconds", "");
    if (!seconds.is_number() || !(seconds.get<double>() >= 0.0))
        reader.fail("'seconds' must be a number >= 0");
    part.seconds = seconds.get<double>();
    const json& embodiments = reader.array(doc, "embodiments", "");
    if (embodiments.empty()) reader.fail("'embodiments' is empty");
    for (std::size_t e = 0; e < embodiments.size(); ++e) {
        std::int64_t base_poses = 0;
        part.parts.push_back(sweep_part_of(reader, embodiments[e],
                                           "embodiments[" + std::to_string(e) + "].",
                                           part.changes.size(), base_poses));
        part.base_poses.push_back(base_poses);
    }
    if (part.content_hash !=
        sweep_content_hash(part.provenance, part.backend, part.share.count))
        reader.fail("'content_hash' does not match the inputs and options it lists");
    return part;
}

std::string read_text_file(const std::string& path) { return part_json::read_text(path); }

SweepPartFile read_sweep_part(const std::string& path) {
    return parse_sweep_part(path, part_json::read_text(path));
}

}  // namespace deltaseek
