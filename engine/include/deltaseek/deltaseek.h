#pragma once

// The one header users include. Everything here speaks the standard library and
// Eigen; the ray tracer stays behind the kernels' pimpl.

#include "deltaseek/atomic_file.h"
#include "deltaseek/candidate_poses.h"
#include "deltaseek/capability.h"
#include "deltaseek/drivable_distance.h"
#include "deltaseek/envelope.h"
#include "deltaseek/error.h"
#include "deltaseek/footprint.h"
#include "deltaseek/greedy_route.h"
#include "deltaseek/kinematics.h"
#include "deltaseek/manifest.h"
#include "deltaseek/occupancy_grid.h"
#include "deltaseek/path_statistics.h"
#include "deltaseek/pose.h"
#include "deltaseek/reports.h"
#include "deltaseek/robot.h"
#include "deltaseek/scenario.h"
#include "deltaseek/scene.h"
#include "deltaseek/scene_bundle.h"
#include "deltaseek/sensor_poses.h"
#include "deltaseek/study.h"
#include "deltaseek/visibility.h"
