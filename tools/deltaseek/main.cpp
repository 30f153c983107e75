// deltaseek: visibility and drivable-distance engine for inspecting changes on a
// construction site. The program is cli_main.cpp's, shared with deltaseek-mpi.
#include "cli_main.h"

int main(int argc, char** argv) { return deltaseek::cli::run_cli(argc, argv); }
