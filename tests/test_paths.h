#pragma once

#include <string>

namespace deltaseek::test {

std::string source_dir();
std::string hall_b_dir();
std::string robot_path();
std::string shared_reference_dir();  // ../shared/reference/deltaseek beside the checkout
std::string cli_path();              // the built deltaseek binary

}  // namespace deltaseek::test
