#pragma once

// A small scan of an IFC file's STEP text for the facts assimp does not give back:
// the schema, the length unit, whether the file is complete, and each product's
// class and name as written (assimp's node names drop the spaces).

#include <cstdint>
#include <string>
#include <unordered_map>

namespace deltaseek {

// Deepest parenthesis nesting the scanner accepts. IFC2X3 nests a few levels: an
// entity's list of lists of typed values (B-spline control points) is 4 inside the
// entity's own parentheses, 5 as a complex instance; the reference building nests
// 2. 64 keeps a wide margin for any exporter and keeps assimp's recursive STEP
// parser (one stack frame per level; 100,000 levels crash it) far from its limit.
inline constexpr int kMaxNesting = 64;

// Largest IFC file read (the scan holds about three copies of the text, assimp
// many more): 1 GiB.
inline constexpr std::uintmax_t kMaxIfcBytes = std::uintmax_t{1} << 30;

struct StepProduct {
    std::string step_class;  // as written: "IFCWALLSTANDARDCASE"
    std::string name;        // decoded STEP string; empty for $
    bool has_body = false;   // a shape representation other than Axis/FootPrint/Box
    int line = 0;            // 1-based line of the entity
};

struct IfcStepInfo {
    std::string schema;                 // "IFC2X3"
    std::string length_unit = "METRE";  // "FOOT", "MILLIMETRE", ...
    double metres_per_unit = 1.0;       // 0.3048 for FOOT
    bool length_unit_declared = false;  // false: no LENGTHUNIT in IFCUNITASSIGNMENT
    std::unordered_map<std::string, StepProduct> products;  // by GlobalId
    std::unordered_map<long, int> entity_lines;  // #id -> 1-based line of the entity
    int lines = 0;
};

// Throws InputError "FILE:LINE: what" for a missing file, text that is not
// ISO-10303-21, a schema other than IFC2X3 (IFC4 and later: assimp reads IFC2X3
// only), an unterminated string or comment, or a file that stops before
// END-ISO-10303-21; (truncated). It checks the structure before assimp sees the
// file: a HEADER and a DATA section, each closed by ENDSEC;, nothing after
// END-ISO-10303-21;, parentheses balanced within each statement and at most
// kMaxNesting deep, every DATA statement an entity instance '#id=NAME(...)' with a
// unique id, every '#n' reference defined, and each product's GlobalId used once.
// Errors name the 1-based line (the last line when the file ends too soon).
IfcStepInfo scan_ifc_step(const std::string& path);

// Decodes a STEP string literal with its quotes: '' -> ', \X\hh, \X2\..\X0\,
// \X4\..\X0\, \S\c; the result is UTF-8.
std::string decode_step_string(const std::string& literal);

}  // namespace deltaseek
