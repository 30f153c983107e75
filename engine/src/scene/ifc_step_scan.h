#pragma once

// A small scan of an IFC file's STEP text for the facts assimp does not give back:
// the schema, the length unit, whether the file is complete, and each product's
// class and name as written (assimp's node names drop the spaces).

#include <string>
#include <unordered_map>

namespace deltaseek {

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
    int lines = 0;
};

// Throws InputError "FILE:LINE: what" for a missing file, text that is not
// ISO-10303-21, a schema other than IFC2X3 (IFC4 and later: assimp reads IFC2X3
// only), an unterminated string or comment, or a file that stops before
// END-ISO-10303-21; (truncated).
IfcStepInfo scan_ifc_step(const std::string& path);

// Decodes a STEP string literal with its quotes: '' -> ', \X\hh, \X2\..\X0\,
// \X4\..\X0\, \S\c; the result is UTF-8.
std::string decode_step_string(const std::string& literal);

}  // namespace deltaseek
