#pragma once

// The study API (target deltaseek::study): the paper's study, trajectory replay, the
// benchmark generators, and the report, figure and file writers. Scoring, distances and
// routes alone need only deltaseek/core.h.

#include "deltaseek/capability.h"
#include "deltaseek/change_sampler.h"
#include "deltaseek/file_set.h"
#include "deltaseek/ground_truth.h"
#include "deltaseek/ifc_import.h"
#include "deltaseek/kinematics.h"
#include "deltaseek/manifest.h"
#include "deltaseek/manifest_writer.h"
#include "deltaseek/mesh_io.h"
#include "deltaseek/mesh_samples.h"
#include "deltaseek/path_statistics.h"
#include "deltaseek/pose.h"
#include "deltaseek/provenance.h"
#include "deltaseek/replay.h"
#include "deltaseek/replay_report.h"
#include "deltaseek/reports.h"
#include "deltaseek/route_paths.h"
#include "deltaseek/scenario.h"
#include "deltaseek/scenario_writer.h"
#include "deltaseek/scene.h"
#include "deltaseek/sdf_world.h"
#include "deltaseek/study.h"
#include "deltaseek/study_report.h"
#include "deltaseek/synthetic_storey.h"
#include "deltaseek/tiled_sweep.h"
#include "deltaseek/trajectory.h"
