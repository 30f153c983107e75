#pragma once

// Everything: the scoring facade (deltaseek/core.h, target deltaseek::engine) and the
// study API (deltaseek/study_api.h, target deltaseek::study). Everything here speaks the
// standard library and Eigen; the ray tracer stays behind the kernels' pimpl.

#include "deltaseek/core.h"
#include "deltaseek/study_api.h"
