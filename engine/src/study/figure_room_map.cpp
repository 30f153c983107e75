#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "deltaseek/study_report.h"
#include "study/route_stops.h"
#include "study/svg_writer.h"

namespace deltaseek {
namespace {

using svg::Point;

constexpr double kMapLeft = 70.0;
constexpr double kMapTop = 64.0;
constexpr double kMapMaxWidth = 540.0;
constexpr double kMapMaxHeight = 820.0;
// A plan wider than kWideAspect x its height (a storey) takes the full width, its
// legends in a row below it, so that it is not squeezed into a strip beside them.
constexpr double kWideAspect = 1.6;
constexpr double kWideMapMaxWidth = 920.0;
constexpr double kMargin = 0.5;  // metres around the drawn content
constexpr double kLegendWidth = 370.0;
// An element whose footprint covers this share of the plan or more (a storey-sized
// covering, slab or roof) is drawn as an outline, whatever its class.
constexpr double kStoreySized = 0.25;
constexpr double kLabelSize = 11.0;

// Route colours on the map: none near a class colour (Okabe-Ito orange, sky blue,
// green, pink, yellow), so a route never reads as a change.
std::string route_colour(Configuration configuration) {
    switch (configuration) {
        case Configuration::kChassis:
            return "#000000";
        case Configuration::kWrist:
            return "#332288";
        case Configuration::kBoth:
            return "#882255";
    }
    return "#666666";
}

// The metre grid's step: 1, 2 or 5 m as the scale allows, then the next of 1, 2, 5 x
// 10^k that keeps the grid to at most 100 lines a direction whatever the scene spans.
double grid_step(double scale, double span) {
    double step = scale >= 28.0 ? 1.0 : scale >= 14.0 ? 2.0 : 5.0;
    if (!std::isfinite(span)) return step;
    for (double decade = 1.0; span / step > 100.0; decade *= 10.0) {
        for (const double mantissa : {1.0, 2.0, 5.0}) {
            step = std::max(step, mantissa * decade);
            if (span / step <= 100.0) break;
        }
    }
    return step;
}

// Plan view: slabs are driven on and ceilings hang overhead, neither is an obstacle.
bool is_floor_or_overhead(const Element& element) {
    return element.ifc_class == "IfcSlab" || element.ifc_class == "IfcCovering" ||
           element.ifc_class == "IfcRoof";
}

double footprint_area(const Element& element) {
    const Eigen::Vector3d size = element.box_size();
    return std::abs(size.x() * size.y());
}

std::string nominal_fill(const Element& element) {
    const std::string& c = element.ifc_class;
    if (c.rfind("IfcWall", 0) == 0 || c == "IfcColumn") return "#8c8c8c";
    if (c == "IfcDoor") return "#dcc7a1";
    if (c == "IfcWindow") return "#bfe0f0";
    return "#d2d2d2";
}

// The element's box projected to the floor: its own yaw rectangle, world metres.
std::vector<Point> footprint(const Element& element) {
    const Eigen::Vector3d size = element.box_size();
    const double yaw = element.pose.rpy.z();
    const Point c = element.pose.xyz.head<2>();
    const Point u(std::cos(yaw), std::sin(yaw));
    const Point v(-std::sin(yaw), std::cos(yaw));
    const double hx = 0.5 * size.x(), hy = 0.5 * size.y();
    return {c + hx * u + hy * v, c - hx * u + hy * v, c - hx * u - hy * v,
            c + hx * u - hy * v};
}

struct LabelBox {
    double x0, y0, x1, y1;
    bool overlaps(const LabelBox& o, double pad = 1.0) const {
        return x0 < o.x1 + pad && o.x0 < x1 + pad && y0 < o.y1 + pad && o.y0 < y1 + pad;
    }
};

// The box a label of `text` takes with its baseline at y, anchored at its start x.
LabelBox label_box(double x, double y, const std::string& text) {
    return {x, y - 0.8 * kLabelSize, x + svg::text_width(text, kLabelSize, true),
            y + 0.25 * kLabelSize};
}

// Where the line through `at` along axis `axis` (0: x, 1: y) enters and leaves the
// convex polygon `box`: the lowest and highest coordinate; `at` itself when it misses.
std::pair<double, double> crossing(const std::vector<Point>& box, const Point& at,
                                   int axis) {
    const int other = 1 - axis;
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (std::size_t k = 0; k < box.size(); ++k) {
        const Point& p = box[k];
        const Point& q = box[(k + 1) % box.size()];
        const double d = q[other] - p[other];
        if (std::abs(d) < 1e-12) {
            if (std::abs(p[other] - at[other]) < 1e-9) {
                lo = std::min({lo, p[axis], q[axis]});
                hi = std::max({hi, p[axis], q[axis]});
            }
            continue;
        }
        const double t = (at[other] - p[other]) / d;
        if (t < 0.0 || t > 1.0) continue;
        const double v = p[axis] + t * (q[axis] - p[axis]);
        lo = std::min(lo, v);
        hi = std::max(hi, v);
    }
    if (!(lo <= hi)) return {at[axis], at[axis]};
    return {lo, hi};
}

struct ChangeShapes {
    const Change* change = nullptr;
    const Element* actual = nullptr;   // drawn filled
    const Element* vacated = nullptr;  // nominal box left behind, drawn dashed
};

ChangeShapes change_shapes(const Change& change, const SceneBundle& bundle) {
    ChangeShapes shapes;
    shapes.change = &change;
    switch (change.type) {
        case ChangeType::kUnexpected:
            shapes.actual =
                change.element ? &*change.element : bundle.actual.find(change.target);
            break;
        case ChangeType::kMissing:
            shapes.vacated = bundle.nominal.find(change.target);
            break;
        case ChangeType::kDisplaced:
            shapes.actual = bundle.actual.find(change.target);
            shapes.vacated = bundle.nominal.find(change.target);
            break;
        case ChangeType::kRotated:
        case ChangeType::kResized:
            shapes.actual = bundle.actual.find(change.target);
            break;
    }
    return shapes;
}

// "T1" of "T1-pallet-stack"; the whole id when it has no short prefix.
std::string short_id(const std::string& id) {
    const std::size_t dash = id.find('-');
    return dash != std::string::npos && dash > 0 && dash <= 4 ? id.substr(0, dash) : id;
}

}  // namespace

Figure room_map_figure(const StudyResult& result, const SceneBundle& bundle,
                       const Robot& /*robot*/) {
    const std::string title = "Room map: changes, candidate poses and routes";
    std::vector<ChangeShapes> shapes;
    for (const Change& change : bundle.scenario.changes) {
        shapes.push_back(change_shapes(change, bundle));
    }

    // World bounds of everything drawn.
    Point lo = Point::Constant(std::numeric_limits<double>::infinity());
    Point hi = -lo;
    const auto grow = [&](const Point& p) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    };
    for (const Element& e : bundle.nominal.elements) {
        for (const Point& p : footprint(e)) grow(p);
    }
    for (const ChangeShapes& s : shapes) {
        for (const Element* e : {s.actual, s.vacated}) {
            if (e == nullptr) continue;
            for (const Point& p : footprint(*e)) grow(p);
        }
    }
    for (const Point& p : result.poses.candidates.positions) grow(p);
    grow(result.start);
    if (!std::isfinite(lo.x())) {
        lo = Point(-1.0, -1.0);
        hi = Point(1.0, 1.0);
    }
    lo -= Point::Constant(kMargin);
    hi += Point::Constant(kMargin);
    const Point span = (hi - lo).cwiseMax(Point::Constant(1e-6));
    const double plan_area = span.x() * span.y();
    const auto is_outline_only = [&](const Element& e) {
        return is_floor_or_overhead(e) || footprint_area(e) >= kStoreySized * plan_area;
    };
    const bool wide = span.x() > kWideAspect * span.y();
    const double max_width = wide ? kWideMapMaxWidth : kMapMaxWidth;
    const double scale = std::min(max_width / span.x(), kMapMaxHeight / span.y());
    const double map_width = span.x() * scale;
    const double map_height = span.y() * scale;
    const auto to_px = [&](const Point& p) {
        return Point(kMapLeft + (p.x() - lo.x()) * scale,
                     kMapTop + (hi.y() - p.y()) * scale);
    };
    const auto polygon_px = [&](const std::vector<Point>& world) {
        std::vector<Point> out;
        for (const Point& p : world) out.push_back(to_px(p));
        return out;
    };

    // Labels: a change's short id ("T1") when it has one, else "#" and its number in
    // the scenario; the Change key lists them with the full id.
    const auto label_of = [&](std::size_t i) {
        const std::string id = short_id(bundle.scenario.changes[i].id);
        // "#7", not "7": the routes' stop numbers are bare.
        return id.size() <= 4 ? id : "#" + std::to_string(i + 1);
    };

    const double legend_left = wide ? kMapLeft : kMapLeft + map_width + 36.0;
    const double width =
        wide ? kMapLeft + std::max(map_width, 2.0 * kLegendWidth + 10.0) + 24.0
             : legend_left + kLegendWidth + 16.0;
    const std::string caption =
        "Top-down view, world frame, equal scale on both axes. Grey: the nominal model "
        "(walls dark, doors and windows light; floor slabs, ceilings and roofs left out, "
        "as they are no obstacles in plan). Coloured: the as-built changes by "
        "observability class, "
        "filled where the as-built box stands, dashed where a nominal box was vacated, "
        "and outlined only where the box is a covering, slab or roof or spans a quarter "
        "of the plan or more. " +
        std::string(
            "Bold labels: the changes' short ids, or their numbers, listed in the "
            "Change key. ") +
        "Dots: the " + std::to_string(result.poses.candidates.positions.size()) +
        " candidate base positions. Lines: each configuration's route from the start "
        "through its stops along the driven path (the shortest drivable path over the "
        "occupancy grid's cell centres, whose length the route charged). Small numbers: "
        "the route's stops in visiting order; a stop is a base position where the robot "
        "halts to take one or more viewpoints (headings or arm postures), listed in "
        "study.md.";
    const std::vector<std::string> caption_lines = svg::caption_lines(caption, width);

    // Legend content, to size the canvas.
    std::vector<svg::LegendEntry> route_entries;
    for (std::size_t k = 0; k < result.configurations.size(); ++k) {
        const ConfigurationResult& r = result.configurations[k];
        svg::LegendEntry e;
        e.label = std::string(to_string(r.configuration)) + ": " +
                  stops_and_viewpoints(result, r.route) + ", " +
                  svg::number(r.route.budget_used, 1) + " m, " +
                  std::to_string(r.detected) + "/" + std::to_string(r.outcomes.size()) +
                  " seen";
        e.swatch = svg::Swatch::kLine;
        e.style.stroke = route_colour(r.configuration);
        e.style.stroke_width = 2.6;
        if (k == 2) e.style.dash = "7 3";
        route_entries.push_back(e);
    }
    std::vector<std::string> classes;
    for (const Change& c : bundle.scenario.changes)
        classes.push_back(c.observability_class);
    const std::vector<svg::ClassGroup> groups = svg::group_by_class(classes);
    // One swatch per class (its colour), one per way a change is drawn (its form).
    std::vector<svg::LegendEntry> class_entries;
    for (const svg::ClassGroup& g : groups) {
        svg::LegendEntry e;
        e.label = g.observability_class + " (" + std::to_string(g.changes.size()) +
                  (g.changes.size() == 1 ? " change)" : " changes)");
        e.style.fill = svg::class_colour(g.observability_class);
        e.style.stroke = "#222222";
        e.style.stroke_width = 0.8;
        class_entries.push_back(e);
    }
    bool any_vacated = false, any_filled = false, any_outline = false;
    for (const ChangeShapes& s : shapes) {
        any_vacated = any_vacated || s.vacated != nullptr;
        for (const Element* e : {s.actual, s.vacated}) {
            if (e == nullptr) continue;
            if (is_outline_only(*e))
                any_outline = true;
            else if (e == s.actual)
                any_filled = true;
        }
    }
    std::vector<svg::LegendEntry> form_entries;
    if (any_filled) {
        svg::LegendEntry e;
        e.label = "as-built box (filled)";
        e.style.fill = "#bbbbbb";
        e.style.stroke = "#222222";
        e.style.stroke_width = 1.1;
        form_entries.push_back(e);
    }
    if (any_vacated) {
        svg::LegendEntry e;
        e.label = "vacated nominal box (dashed)";
        e.swatch = svg::Swatch::kDashedLine;
        e.style.stroke = "#222222";
        e.style.stroke_width = 1.6;
        e.style.dash = "4 2";
        form_entries.push_back(e);
    }
    if (any_outline) {
        svg::LegendEntry e;
        e.label = "covering, slab or storey-sized (outline)";
        e.style.stroke = "#222222";
        e.style.stroke_width = 2.0;
        e.style.dash = "6 3";
        form_entries.push_back(e);
    }
    std::vector<svg::LegendEntry> model_entries;
    const auto model_entry = [&](const std::string& label, const std::string& fill) {
        svg::LegendEntry e;
        e.label = label;
        e.style.fill = fill;
        e.style.stroke = "#444444";
        e.style.stroke_width = 0.8;
        model_entries.push_back(e);
    };
    model_entry("wall", "#8c8c8c");
    model_entry("door", "#dcc7a1");
    model_entry("window", "#bfe0f0");
    model_entry("other nominal element", "#d2d2d2");
    {
        svg::LegendEntry e;
        e.label = "candidate base position";
        e.swatch = svg::Swatch::kDot;
        e.style.fill = "#777777";
        model_entries.push_back(e);
        e = {};
        e.label = "start";
        e.swatch = svg::Swatch::kDot;
        e.style.fill = "#ffffff";
        e.style.stroke = "#000000";
        e.style.stroke_width = 2.0;
        model_entries.push_back(e);
    }
    // The change key: label, id and kind, text only (the class shows on the plan).
    std::vector<std::string> key_rows;
    for (std::size_t i = 0; i < bundle.scenario.changes.size(); ++i) {
        const Change& c = bundle.scenario.changes[i];
        key_rows.push_back(label_of(i) + ": " + c.id + " (" + to_string(c.type) + ")");
    }
    double key_column = 0.0;
    for (const std::string& row : key_rows)
        key_column = std::max(key_column, svg::text_width(row, 11.0) + 18.0);
    const double legend_gap = 10.0;
    const std::vector<std::pair<std::string, const std::vector<svg::LegendEntry>*>>
        legends{{"Routes", &route_entries},
                {"Changes by class", &class_entries},
                {"How a change is drawn", &form_entries},
                {"Model", &model_entries}};
    const double content_width = width - kMapLeft - 24.0;
    const int key_columns =
        wide ? std::max(1, static_cast<int>(content_width / std::max(key_column, 1.0)))
             : 1;
    const int key_lines = static_cast<int>((key_rows.size() + key_columns - 1) /
                                           static_cast<std::size_t>(key_columns));
    const double key_height =
        key_rows.empty() ? 0.0 : svg::legend_height("Change key", key_lines);

    // Where the legends go: beside the map in one column, or below it in a row.
    std::vector<Point> legend_at;
    double legends_bottom = kMapTop;
    if (wide) {
        double x = legend_left, y = kMapTop + map_height + 64.0, row_height = 0.0;
        const double box_width = kLegendWidth;
        for (const auto& [heading, entries] : legends) {
            if (x + box_width > legend_left + content_width + 1e-9) {
                x = legend_left;
                y += row_height + legend_gap;
                row_height = 0.0;
            }
            legend_at.emplace_back(x, y);
            row_height =
                std::max(row_height, svg::legend_height(heading, entries->size()));
            x += box_width + legend_gap;
        }
        legends_bottom = y + row_height + legend_gap;
    } else {
        double y = kMapTop;
        for (const auto& [heading, entries] : legends) {
            legend_at.emplace_back(legend_left, y);
            y += svg::legend_height(heading, entries->size()) + legend_gap;
        }
        legends_bottom = y;
    }
    const double key_top = legends_bottom;
    const double axes_top = key_top + (key_rows.empty() ? 0.0 : key_height + legend_gap);
    const double legend_total = axes_top + 70.0;  // the axes glyph
    const double content_bottom = std::max(kMapTop + map_height + 64.0, legend_total);
    const double caption_top = content_bottom + 20.0;
    const double height = svg::height_with_caption(caption_top, caption_lines.size());

    svg::Document doc(width, height, title);
    const std::string scene = result.scene_name.empty() ? bundle.name : result.scene_name;
    svg::heading(doc, title, scene + ": plan view, x and y in metres (world frame)");

    // Metre grid and tick labels.
    doc.begin_group("grid");
    const double step = grid_step(scale, std::max(hi.x() - lo.x(), hi.y() - lo.y()));
    svg::Style grid;
    grid.stroke = "#ececec";
    grid.stroke_width = 0.8;
    svg::TextStyle tick;
    tick.size = 10.5;
    tick.anchor = "middle";
    // Counted in whole steps: x += step stands still once x is far beyond step.
    for (double k = std::ceil(lo.x() / step); k * step <= hi.x() + 1e-9; k += 1.0) {
        const double x = k * step;
        const double X = to_px(Point(x, 0.0)).x();
        doc.line(X, kMapTop, X, kMapTop + map_height, grid);
        doc.text(X, kMapTop + map_height + 15.0, svg::number(x, 0), tick);
    }
    tick.anchor = "end";
    for (double k = std::ceil(lo.y() / step); k * step <= hi.y() + 1e-9; k += 1.0) {
        const double y = k * step;
        const double Y = to_px(Point(0.0, y)).y();
        doc.line(kMapLeft, Y, kMapLeft + map_width, Y, grid);
        doc.text(kMapLeft - 5.0, Y + 3.5, svg::number(y, 0), tick);
    }
    svg::TextStyle axis_label;
    axis_label.size = 12.0;
    axis_label.anchor = "middle";
    doc.text(kMapLeft + map_width / 2.0, kMapTop + map_height + 32.0, "x (m)",
             axis_label);
    axis_label.rotate = -90.0;
    doc.text(30.0, kMapTop + map_height / 2.0, "y (m)", axis_label);
    doc.end_group();

    // Nominal model, without floor slabs, ceilings and storey-sized boxes: they are no
    // obstacles in plan, and their edges (dotted before) crossed the room wherever a
    // slab ended.
    doc.begin_group("nominal model");
    for (const Element& e : bundle.nominal.elements) {
        if (is_outline_only(e)) continue;
        svg::Style style;
        style.fill = nominal_fill(e);
        style.stroke = "#444444";
        style.stroke_width = 0.8;
        doc.polygon(polygon_px(footprint(e)), style);
    }
    doc.end_group();

    // Candidate positions.
    doc.begin_group("candidate positions");
    svg::Style dot;
    dot.fill = "#777777";
    for (const Point& p : result.poses.candidates.positions) {
        const Point q = to_px(p);
        doc.circle(q.x(), q.y(), 2.2, dot);
    }
    doc.end_group();

    // Changes by class; their labels go on top of the routes, drawn later. Outlines
    // (storey-sized boxes) first, so the small boxes stay on top.
    doc.begin_group("changes");
    struct Anchor {
        std::size_t change;
        std::vector<Point> box;  // px
        bool outline;
    };
    std::vector<Anchor> anchors;
    for (const bool outlines : {true, false}) {
        for (std::size_t i = 0; i < shapes.size(); ++i) {
            const ChangeShapes& s = shapes[i];
            const Element* main = s.actual != nullptr ? s.actual : s.vacated;
            if (main == nullptr || is_outline_only(*main) != outlines) continue;
            const std::string colour = svg::class_colour(s.change->observability_class);
            std::vector<Point> box;
            if (s.vacated != nullptr) {
                // Missing: the vacated box in the class colour; displaced: a dark
                // outline beside the filled actual box.
                svg::Style vacated;
                if (s.actual == nullptr && !is_outline_only(*s.vacated)) {
                    vacated.fill = colour;
                    vacated.fill_opacity = 0.35;
                }
                vacated.stroke = s.actual != nullptr ? "#222222" : colour;
                vacated.stroke_width = 1.8;
                vacated.dash = "4 2";
                box = polygon_px(footprint(*s.vacated));
                doc.polygon(box, vacated);
            }
            if (s.actual != nullptr) {
                box = polygon_px(footprint(*s.actual));
                if (is_outline_only(*s.actual)) {
                    // A dark line under a class-coloured dash: visible on any ground.
                    svg::Style under;
                    under.stroke = "#222222";
                    under.stroke_width = 3.4;
                    under.stroke_opacity = 0.5;
                    doc.polygon(box, under);
                    svg::Style outline;
                    outline.stroke = colour;
                    outline.stroke_width = 2.2;
                    outline.dash = "6 3";
                    doc.polygon(box, outline);
                } else {
                    svg::Style actual;
                    actual.fill = colour;
                    actual.fill_opacity = 0.9;
                    actual.stroke = "#222222";
                    actual.stroke_width = 1.1;
                    doc.polygon(box, actual);
                }
            }
            anchors.push_back({i, box, outlines});
        }
    }
    doc.end_group();

    // Label placement: beside the box (right, left, above, below), then further out
    // on a spiral with a leader line, taking the first spot inside the map that
    // overlaps no label placed before; small boxes first, as they have fewest spots.
    std::sort(anchors.begin(), anchors.end(), [](const Anchor& a, const Anchor& b) {
        const auto extent = [](const Anchor& x) {
            double w = 0.0;
            for (const Point& p : x.box) w = std::max(w, (p - x.box[0]).norm());
            return w;
        };
        if (a.outline != b.outline) return !a.outline;
        const double ea = extent(a), eb = extent(b);
        return ea != eb ? ea < eb : a.change < b.change;
    });
    struct Label {
        double x, y;
        std::string text;
        std::optional<Point> leader_from;  // px, when placed away from its box
        std::optional<Point> leader_to;
    };
    std::vector<Label> labels;
    std::vector<LabelBox> taken;
    // Start and stop markers are not covered either.
    {
        const Point q = to_px(result.start);
        taken.push_back({q.x() - 48.0, q.y() - 10.0, q.x() + 8.0, q.y() + 8.0});
        for (const ConfigurationResult& r : result.configurations) {
            for (const RouteStation& station : r.route.stations) {
                const std::optional<Point> xy = station_xy(result, station);
                if (!xy) continue;
                const Point p = to_px(*xy);
                taken.push_back({p.x() - 6.0, p.y() - 6.0, p.x() + 6.0, p.y() + 6.0});
            }
        }
    }
    const LabelBox map_box{kMapLeft + 2.0, kMapTop + 2.0, kMapLeft + map_width - 2.0,
                           kMapTop + map_height - 2.0};
    const auto inside = [&](const LabelBox& b) {
        return b.x0 >= map_box.x0 && b.x1 <= map_box.x1 && b.y0 >= map_box.y0 &&
               b.y1 <= map_box.y1;
    };
    for (const Anchor& a : anchors) {
        const std::string text = label_of(a.change);
        const double w = svg::text_width(text, kLabelSize, true);
        double min_x = a.box[0].x(), max_x = min_x, min_y = a.box[0].y(), max_y = min_y;
        for (const Point& p : a.box) {
            min_x = std::min(min_x, p.x());
            max_x = std::max(max_x, p.x());
            min_y = std::min(min_y, p.y());
            max_y = std::max(max_y, p.y());
        }
        // An outline's label sits at a corner or an edge's middle of the outline itself
        // (the topmost first), not in the middle of the plan.
        std::vector<Point> on_outline;
        if (a.outline) {
            on_outline = a.box;
            std::sort(on_outline.begin(), on_outline.end(),
                      [](const Point& p, const Point& q) {
                          return p.y() != q.y() ? p.y() < q.y() : p.x() < q.x();
                      });
            for (std::size_t k = 0; k < a.box.size(); ++k)
                on_outline.push_back(0.5 * (a.box[k] + a.box[(k + 1) % a.box.size()]));
        }
        const Point centre = a.outline
                                 ? on_outline.front()
                                 : Point(0.5 * (min_x + max_x), 0.5 * (min_y + max_y));
        const double cy = centre.y() + 4.0;
        std::vector<std::pair<Point, bool>> spots;  // baseline start, needs a leader
        if (a.outline) {
            for (const Point& p : on_outline) {
                spots.push_back({Point(p.x() + 4.0, p.y() + 14.0), false});
                spots.push_back({Point(p.x() - 4.0 - w, p.y() + 14.0), false});
                spots.push_back({Point(p.x() + 4.0, p.y() - 4.0), false});
                spots.push_back({Point(p.x() - 4.0 - w, p.y() - 4.0), false});
            }
        } else {
            // Beside the box where it is, through its centre: a long diagonal box's
            // bounding box would put the label far from the box itself.
            const auto [xl, xr] = crossing(a.box, centre, 0);
            const auto [yt, yb] = crossing(a.box, centre, 1);
            const bool left_first = 0.5 * (min_x + max_x) > kMapLeft + 0.55 * map_width;
            const Point right(xr + 4.0, cy), left(xl - 4.0 - w, cy);
            spots.push_back({left_first ? left : right, false});
            spots.push_back({left_first ? right : left, false});
            spots.push_back({Point(centre.x() - w / 2.0, yt - 4.0), false});
            spots.push_back({Point(centre.x() - w / 2.0, yb + 12.0), false});
        }
        for (int ring = 1; ring <= 12; ++ring) {
            const double r = 14.0 * ring;
            for (int k = 0; k < 16; ++k) {
                const double t = 2.0 * 3.14159265358979 * k / 16.0;
                spots.push_back({Point(centre.x() + r * std::cos(t) - w / 2.0,
                                       centre.y() - r * std::sin(t) + 4.0),
                                 true});
            }
        }
        std::optional<std::size_t> chosen;
        for (std::size_t k = 0; k < spots.size() && !chosen; ++k) {
            const LabelBox b = label_box(spots[k].first.x(), spots[k].first.y(), text);
            if (!inside(b)) continue;
            bool free = true;
            for (const LabelBox& t : taken) free = free && !b.overlaps(t);
            if (free) chosen = k;
        }
        const std::size_t k = chosen.value_or(0);
        const Point at = spots[k].first;
        taken.push_back(label_box(at.x(), at.y(), text));
        Label label{at.x(), at.y(), text, std::nullopt, std::nullopt};
        if (spots[k].second) {
            label.leader_from = centre;
            label.leader_to = Point(at.x() + w / 2.0, at.y() - 0.3 * kLabelSize);
        }
        labels.push_back(label);
    }

    // Routes, each nudged a few pixels so shared legs stay visible.
    const std::size_t n_routes = result.configurations.size();
    for (std::size_t k = 0; k < n_routes; ++k) {
        const ConfigurationResult& r = result.configurations[k];
        const std::string name = to_string(r.configuration);
        const std::string colour = route_colour(r.configuration);
        const double nudge = (static_cast<double>(k) - 0.5 * (n_routes - 1)) * 3.5;
        const Point offset(nudge, nudge);
        doc.begin_group(name + " route");
        // The route as driven: the legs' polylines (route_paths.h) when the result
        // has them, else straight segments between the base positions (a result
        // made without legs).
        const bool driven = r.legs.size() == r.route.stations.size();
        std::vector<Point> line{to_px(result.start) + offset};
        if (driven) {
            for (const DrivenPath& leg : r.legs) {
                for (std::size_t i = 1; i < leg.points.size(); ++i)
                    line.push_back(to_px(leg.points[i]) + offset);
            }
        }
        // A stop: consecutive stations at one base position (other headings or arm
        // postures), numbered in visiting order; a position visited again gets both.
        std::vector<Point> stops;  // distinct base positions, first-visit order
        std::vector<std::string> numbers;
        int stop_count = 0;
        std::optional<Point> previous;
        for (std::size_t s = 0; s < r.route.stations.size(); ++s) {
            const std::optional<Point> at = station_xy(result, r.route.stations[s]);
            if (!at) continue;
            const Point xy = *at;
            if (previous && (*previous - xy).norm() <= 1e-9) continue;
            previous = xy;
            ++stop_count;
            if (!driven) line.push_back(to_px(xy) + offset);
            std::size_t i = 0;
            while (i < stops.size() && (stops[i] - xy).norm() > 1e-9) ++i;
            if (i == stops.size()) {
                stops.push_back(xy);
                numbers.emplace_back();
            }
            numbers[i] += (numbers[i].empty() ? "" : ",") + std::to_string(stop_count);
        }
        svg::Style path;
        path.stroke = colour;
        path.stroke_width = 2.6;
        path.stroke_opacity = 0.9;
        if (k == 2) path.dash = "7 3";
        if (line.size() >= 2) doc.polyline(line, path);
        svg::Style stop;
        stop.fill = colour;
        stop.stroke = "#ffffff";
        stop.stroke_width = 1.2;
        svg::TextStyle number;
        number.size = 10.5;
        number.bold = true;
        number.fill = colour;
        number.halo = 3.0;
        // Number placement per route: up-left, up-right, down-right.
        const Point label_offsets[] = {Point(-7.0, -6.0), Point(7.0, -6.0),
                                       Point(7.0, 14.0)};
        const Point label_offset = label_offsets[k % 3];
        number.anchor = label_offset.x() < 0.0 ? "end" : "start";
        for (std::size_t i = 0; i < stops.size(); ++i) {
            const Point q = to_px(stops[i]) + offset;
            doc.circle(q.x(), q.y(), 4.2, stop);
            doc.text(q.x() + label_offset.x(), q.y() + label_offset.y(), numbers[i],
                     number);
        }
        doc.end_group();
    }

    doc.begin_group("change labels");
    svg::Style leader;
    leader.stroke = "#111111";
    leader.stroke_width = 0.8;
    svg::TextStyle change_label;
    change_label.size = kLabelSize;
    change_label.bold = true;
    change_label.halo = 3.0;
    change_label.fill = "#111111";
    for (const Label& label : labels) {
        if (label.leader_from) {
            doc.line(label.leader_from->x(), label.leader_from->y(), label.leader_to->x(),
                     label.leader_to->y(), leader);
        }
    }
    for (const Label& label : labels)
        doc.text(label.x, label.y, label.text, change_label);
    doc.end_group();

    // Start.
    {
        const Point q = to_px(result.start);
        svg::Style start;
        start.fill = "#ffffff";
        start.stroke = "#000000";
        start.stroke_width = 2.2;
        doc.circle(q.x(), q.y(), 7.0, start);
        svg::TextStyle label;
        label.size = 11.5;
        label.bold = true;
        label.halo = 3.0;
        label.anchor = "end";
        doc.text(q.x() - 11.0, q.y() + 4.0, "start", label);
    }

    svg::Style frame;
    frame.stroke = "#555555";
    frame.stroke_width = 1.0;
    doc.rect(kMapLeft, kMapTop, map_width, map_height, frame);

    // Scale bar under the map.
    {
        const double bar_m = step * 2.0;
        const double y = kMapTop + map_height + 48.0;
        svg::Style black;
        black.fill = "#000000";
        svg::Style white;
        white.fill = "#ffffff";
        white.stroke = "#000000";
        white.stroke_width = 1.0;
        doc.rect(kMapLeft, y, step * scale, 6.0, black);
        doc.rect(kMapLeft + step * scale, y, step * scale, 6.0, white);
        svg::TextStyle label;
        label.size = 10.5;
        doc.text(kMapLeft + bar_m * scale + 8.0, y + 7.0, svg::number(bar_m, 0) + " m",
                 label);
    }

    // Legends, the change key and the axes glyph.
    const double box_width = kLegendWidth;
    for (std::size_t i = 0; i < legends.size(); ++i) {
        svg::legend(doc, legend_at[i].x(), legend_at[i].y(), box_width, legends[i].first,
                    *legends[i].second);
    }
    if (!key_rows.empty()) {
        const double key_width = wide ? content_width : kLegendWidth;
        doc.begin_group("change key");
        const double first_row = svg::legend_frame(doc, legend_left, key_top, key_width,
                                                   key_height, "Change key");
        svg::TextStyle row_style;
        row_style.size = 11.0;
        for (std::size_t i = 0; i < key_rows.size(); ++i) {
            const int column = static_cast<int>(i) / key_lines;
            const int line = static_cast<int>(i) % key_lines;
            doc.text(legend_left + 8.0 + column * key_column,
                     first_row + 17.0 * line + 12.5, key_rows[i], row_style);
        }
        doc.end_group();
    }
    {
        const Point o(legend_left + 24.0, axes_top + 50.0);
        svg::Style arrow;
        arrow.stroke = "#000000";
        arrow.stroke_width = 1.6;
        doc.line(o.x(), o.y(), o.x() + 36.0, o.y(), arrow);
        doc.line(o.x(), o.y(), o.x(), o.y() - 36.0, arrow);
        svg::Style head;
        head.fill = "#000000";
        const std::vector<Point> hx{Point(o.x() + 42.0, o.y()),
                                    Point(o.x() + 34.0, o.y() - 4.0),
                                    Point(o.x() + 34.0, o.y() + 4.0)};
        const std::vector<Point> hy{Point(o.x(), o.y() - 42.0),
                                    Point(o.x() - 4.0, o.y() - 34.0),
                                    Point(o.x() + 4.0, o.y() - 34.0)};
        doc.polygon(hx, head);
        doc.polygon(hy, head);
        svg::TextStyle label;
        label.size = 11.0;
        doc.text(o.x() + 46.0, o.y() + 4.0, "+x", label);
        doc.text(o.x() - 6.0, o.y() - 46.0, "+y (up on the map)", label);
    }

    svg::caption(doc, caption_top, caption_lines);
    return {"figure_room_map.svg", title, doc.str()};
}

}  // namespace deltaseek
