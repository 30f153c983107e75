#include <string>
#include <string_view>
#include <vector>

#include "deltaseek/study_report.h"
#include "study/svg_writer.h"

namespace deltaseek {
namespace {

constexpr char kStyle[] =
    R"(body { font-family: "DejaVu Sans", Verdana, Arial, sans-serif; color: #222;
  margin: 0; background: #f6f6f4; line-height: 1.45; }
main { max-width: 1040px; margin: 0 auto; padding: 24px 32px 48px; background: #fff; }
@media (max-width: 640px) { main { padding: 12px 10px 32px; } }
.table-scroll { max-width: 100%; overflow-x: auto; -webkit-overflow-scrolling: touch; }
h1 { font-size: 1.7em; margin-top: 0.3em; }
h2 { font-size: 1.3em; margin-top: 1.8em; border-bottom: 1px solid #ddd; padding-bottom: 4px; }
h3 { font-size: 1.08em; margin-top: 1.3em; }
table { border-collapse: collapse; margin: 0.6em 0 1.2em; font-size: 0.88em; }
th, td { border: 1px solid #d4d4d4; padding: 3px 8px; vertical-align: top; }
th { background: #f0f0ee; }
td.num, th.num { text-align: right; font-variant-numeric: tabular-nums; }
tr:nth-child(even) td { background: #fafafa; }
code { background: #f1f1f1; padding: 0 3px; }
figure { margin: 1.2em 0 2em; }
figure svg { max-width: 100%; height: auto; border: 1px solid #e2e2e2; }
figcaption { font-size: 0.9em; color: #555; margin-top: 4px; }
)";

std::string html_escape(std::string_view text) { return svg::escape(text); }

// Inline Markdown of study.md: backslash escapes, **bold**, `code`; everything else
// is text.
std::string inline_html(std::string_view text) {
    std::string out;
    bool bold = false, code = false;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (c == '\\' && i + 1 < text.size() && !code) {
            out += html_escape(text.substr(++i, 1));
        } else if (c == '`') {
            out += code ? "</code>" : "<code>";
            code = !code;
        } else if (!code && c == '*' && i + 1 < text.size() && text[i + 1] == '*') {
            out += bold ? "</strong>" : "<strong>";
            bold = !bold;
            ++i;
        } else {
            out += html_escape(text.substr(i, 1));
        }
    }
    if (code) out += "</code>";
    if (bold) out += "</strong>";
    return out;
}

// Cells of a table row: split at '|' not escaped, outer pipes dropped.
std::vector<std::string> split_row(std::string_view line) {
    std::vector<std::string> cells;
    std::string cell;
    for (std::size_t i = 0; i < line.size(); ++i) {
        if (line[i] == '\\' && i + 1 < line.size()) {
            cell += line.substr(i, 2);
            ++i;
        } else if (line[i] == '|') {
            cells.push_back(cell);
            cell.clear();
        } else {
            cell += line[i];
        }
    }
    cells.push_back(cell);
    if (!cells.empty() && cells.front().find_first_not_of(' ') == std::string::npos) {
        cells.erase(cells.begin());
    }
    if (!cells.empty() && cells.back().find_first_not_of(' ') == std::string::npos) {
        cells.pop_back();
    }
    for (std::string& c : cells) {
        const std::size_t b = c.find_first_not_of(' ');
        const std::size_t e = c.find_last_not_of(' ');
        c = b == std::string::npos ? "" : c.substr(b, e - b + 1);
    }
    return cells;
}

bool starts_with(std::string_view text, std::string_view prefix) {
    return text.substr(0, prefix.size()) == prefix;
}

std::string table_html(const std::vector<std::string>& lines) {
    const std::vector<std::string> header = split_row(lines[0]);
    std::vector<bool> right(header.size(), false);
    std::size_t body = 1;
    if (lines.size() > 1 && lines[1].find("---") != std::string::npos) {
        const std::vector<std::string> align = split_row(lines[1]);
        for (std::size_t i = 0; i < align.size() && i < right.size(); ++i) {
            right[i] = !align[i].empty() && align[i].back() == ':';
        }
        body = 2;
    }
    const auto cell = [&](const char* tag, std::size_t i, const std::string& text) {
        std::string open = std::string("<") + tag;
        if (i < right.size() && right[i]) open += " class=\"num\"";
        return open + ">" + inline_html(text) + "</" + tag + ">";
    };
    std::string out = "<div class=\"table-scroll\">\n<table>\n<thead><tr>";
    for (std::size_t i = 0; i < header.size(); ++i) out += cell("th", i, header[i]);
    out += "</tr></thead>\n<tbody>\n";
    for (std::size_t r = body; r < lines.size(); ++r) {
        const std::vector<std::string> cells = split_row(lines[r]);
        out += "<tr>";
        for (std::size_t i = 0; i < cells.size(); ++i) out += cell("td", i, cells[i]);
        out += "</tr>\n";
    }
    return out + "</tbody>\n</table>\n</div>\n";
}

// The Markdown subset study.md is written in: ATX headings, paragraphs, two-level
// "- " lists, pipe tables, and image lines, which become the inline figures.
std::string markdown_to_html(const std::string& markdown,
                             const std::vector<Figure>& figures) {
    std::vector<std::string> lines;
    std::size_t begin = 0;
    while (begin <= markdown.size()) {
        std::size_t end = markdown.find('\n', begin);
        if (end == std::string::npos) end = markdown.size();
        lines.push_back(markdown.substr(begin, end - begin));
        begin = end + 1;
    }
    std::string out;
    std::vector<std::string> paragraph;
    int list_depth = 0;  // open <ul> levels
    bool item_open[3] = {false, false, false};
    const auto close_paragraph = [&] {
        if (paragraph.empty()) return;
        std::string text;
        for (const std::string& l : paragraph) text += (text.empty() ? "" : " ") + l;
        out += "<p>" + inline_html(text) + "</p>\n";
        paragraph.clear();
    };
    const auto close_lists = [&](int depth) {
        while (list_depth > depth) {
            if (item_open[list_depth]) out += "</li>\n";
            item_open[list_depth] = false;
            out += "</ul>\n";
            --list_depth;
        }
    };
    for (std::size_t i = 0; i < lines.size(); ++i) {
        const std::string& line = lines[i];
        if (line.empty()) {
            close_paragraph();
            close_lists(0);
            continue;
        }
        int level = 0;
        while (level < 6 && level < static_cast<int>(line.size()) && line[level] == '#')
            ++level;
        if (level > 0 && level < static_cast<int>(line.size()) && line[level] == ' ') {
            close_paragraph();
            close_lists(0);
            const std::string tag = "h" + std::to_string(level);
            out += "<" + tag + ">" +
                   inline_html(std::string_view(line).substr(level + 1)) + "</" + tag +
                   ">\n";
            continue;
        }
        if (starts_with(line, "|")) {
            close_paragraph();
            close_lists(0);
            std::vector<std::string> table;
            while (i < lines.size() && starts_with(lines[i], "|"))
                table.push_back(lines[i++]);
            --i;
            out += table_html(table);
            continue;
        }
        if (starts_with(line, "![") && line.find("](") != std::string::npos &&
            line.back() == ')') {
            close_paragraph();
            close_lists(0);
            const std::size_t mid = line.find("](");
            const std::string file = line.substr(mid + 2, line.size() - mid - 3);
            const std::string alt = line.substr(2, mid - 2);
            const Figure* figure = nullptr;
            for (const Figure& f : figures) {
                if (f.file_name == file) figure = &f;
            }
            const std::string id = file.substr(0, file.rfind('.'));
            out += "<figure id=\"" + html_escape(id) + "\">\n";
            if (figure != nullptr) {
                out += figure->svg;
            } else {
                out += "<img src=\"" + html_escape(file) + "\" alt=\"" +
                       inline_html(alt) + "\">\n";
            }
            out += "<figcaption>" + inline_html(alt) + " (" + html_escape(file) +
                   ")</figcaption>\n</figure>\n";
            continue;
        }
        const std::size_t indent = line.find_first_not_of(' ');
        if (indent != std::string::npos &&
            starts_with(std::string_view(line).substr(indent), "- ")) {
            close_paragraph();
            const int depth = indent >= 2 ? 2 : 1;
            if (depth > list_depth) {
                while (list_depth < depth) {
                    out += "\n<ul>\n";
                    ++list_depth;
                }
            } else {
                close_lists(depth);
                if (item_open[depth]) out += "</li>\n";
            }
            out += "<li>" + inline_html(std::string_view(line).substr(indent + 2));
            item_open[depth] = true;
            continue;
        }
        close_lists(0);
        paragraph.push_back(line);
    }
    close_paragraph();
    close_lists(0);
    return out;
}

}  // namespace

std::vector<Figure> study_figures(const StudyResult& result, const SceneBundle& bundle,
                                  const Robot& robot) {
    return {
        envelope_figure(result, bundle, robot), pose_share_figure(result, bundle, robot),
        distance_figure(result, bundle, robot), room_map_figure(result, bundle, robot)};
}

std::string report_html(std::string_view title, const std::string& markdown,
                        const std::vector<Figure>& figures) {
    std::string out =
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
        "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
        "<title>" +
        html_escape(title) + "</title>\n<style>\n" + kStyle +
        "</style>\n</head>\n<body>\n<main>\n";
    out += markdown_to_html(markdown, figures);
    out += "</main>\n</body>\n</html>\n";
    return out;
}

namespace {

std::string study_title(const StudyResult& result, const SceneBundle& bundle) {
    return "deltaseek study: " +
           (result.scene_name.empty() ? bundle.name : result.scene_name);
}

}  // namespace

std::string study_html(const StudyResult& result, const SceneBundle& bundle,
                       const Robot& robot) {
    return report_html(study_title(result, bundle), study_markdown(result, bundle, robot),
                       study_figures(result, bundle, robot));
}

std::string study_html(const Provenance& provenance, const StudyResult& result,
                       const SceneBundle& bundle, const Robot& robot) {
    return report_html(study_title(result, bundle),
                       study_markdown(provenance, result, bundle, robot),
                       study_figures(result, bundle, robot));
}

}  // namespace deltaseek
