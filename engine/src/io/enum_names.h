#pragma once

#include <initializer_list>
#include <string>
#include <string_view>

#include "deltaseek/error.h"

namespace deltaseek {

// The from_string<Enum> of an enum with a to_string: the value in `values` whose name is
// `text`, else ArgumentError(type, "unknown value 'TEXT' (known: a, b, c)").
template <class Enum>
Enum enum_from_string(const char* type, std::string_view text,
                      std::initializer_list<Enum> values) {
    std::string known;
    for (const Enum value : values) {
        if (text == to_string(value)) return value;
        known.append(known.empty() ? "" : ", ").append(to_string(value));
    }
    throw ArgumentError(
        type, "unknown value '" + std::string(text) + "' (known: " + known + ")");
}

}  // namespace deltaseek
