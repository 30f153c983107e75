#include "test_paths.h"

namespace deltaseek::test {

std::string source_dir() { return DELTASEEK_SOURCE_DIR; }
std::string hall_b_dir() { return source_dir() + "/scenes/hall_b"; }
std::string robot_path() { return source_dir() + "/scenes/robots/husky_a300_ur5e.yaml"; }
std::string shared_reference_dir() { return source_dir() + "/../shared/reference/deltaseek"; }
std::string cli_path() { return DELTASEEK_CLI_PATH; }

}  // namespace deltaseek::test
