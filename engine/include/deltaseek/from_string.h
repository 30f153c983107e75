#pragma once

#include <string_view>

namespace deltaseek {

// from_string<MissReason>("routing"): the value of an enum whose to_string is `text`,
// for the enums whose headers declare a specialisation (MissReason, EvidenceSource,
// ...). Throws ArgumentError (error.h) naming the enum and the value and listing the
// known ones: "MissReason: unknown value 'route' (known: capability, routing)".
template <class Enum>
Enum from_string(std::string_view text);

}  // namespace deltaseek
