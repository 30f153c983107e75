#include <cstdio>
#include <string>
#include <variant>

#include "deltaseek/report_page.h"
#include "io/build_info.h"
#include "study/text_cells.h"

namespace deltaseek {
namespace {

using textfmt::md;

// An option's value as the JSON header holds it, in prose: true/false, numbers
// without trailing zeros, lists space-separated.
std::string option_text(const OptionValue& value) {
    struct Visitor {
        std::string operator()(bool v) const { return v ? "true" : "false"; }
        std::string operator()(std::int64_t v) const { return std::to_string(v); }
        std::string operator()(double v) const { return number(v); }
        std::string operator()(const std::string& v) const {
            return v.empty() ? "(none)" : md(v);
        }
        std::string operator()(const std::vector<double>& v) const {
            std::string text;
            for (const double x : v) text += (text.empty() ? "" : " ") + number(x);
            return text.empty() ? "(none)" : text;
        }
        static std::string number(double v) {
            char buffer[64];
            std::snprintf(buffer, sizeof buffer, "%.10g", v);
            return buffer;
        }
    };
    return std::visit(Visitor{}, value);
}

}  // namespace

std::string provenance_markdown(const Provenance& provenance) {
    const BuildInfo& build = build_info();
    std::string out = "## Provenance\n\n";
    const bool dirty = build.commit.size() > 40 &&
                       build.commit.compare(build.commit.size() - 6, 6, "+dirty") == 0;
    out += "- deltaseek " + md(build.version) + ", commit " +
           md(build.commit.substr(0, 12)) + (dirty ? "+dirty" : "") + "\n";
    out += "- command: `deltaseek " + provenance.command + "`\n";
    out += "- input files (SHA-256, first 12 hex digits):\n";
    if (provenance.inputs.empty()) out += "  - none (generated in memory)\n";
    for (const InputFile& file : provenance.inputs) {
        out += "  - " + md(file.role) + ": " + md(file.path) + " (" +
               file.sha256.substr(0, 12) + ")\n";
    }
    out += "- options:";
    if (provenance.options.empty()) out += " none";
    std::string options;
    for (const auto& [name, value] : provenance.options)
        options += (options.empty() ? " " : ", ") + md(name) + " " + option_text(value);
    out += options + "\n";
    return out;
}

}  // namespace deltaseek
