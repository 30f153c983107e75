#!/usr/bin/env python3
"""A small view planner with deltaseek as its scoring backend.

It scores every candidate camera pose (chassis and wrist) against the scene's changes
once, then loops: pick the pose with the best expected gain per drivable metre from
where the robot is, drive there, "observe" (score that one pose again, as a planner
would score the pose it actually reached), update its belief, replan from the new
position, until the driving budget is spent, every change is resolved or no pose would gain
enough.

The belief is one residual uncertainty per change (1 at the start); a pose resolves a
change by r = clip((V - 0.05) / 0.30, 0, 1) (the paper's resolution model,
docs/model.md section 7), and observing multiplies the residual by 1 - r.

  PYTHONPATH=build/release/python python3 examples/python/view_planner.py
"""

import argparse
import sys

import numpy as np

import deltaseek


def resolution(visibility):
    return np.clip((visibility - 0.05) / 0.30, 0.0, 1.0)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scene", default=deltaseek.default_scene_dir(),
                        help="scene folder (default: the shipped Hall B)")
    parser.add_argument("--budget", type=float, default=None,
                        help="metres of driving (default: the scene's)")
    parser.add_argument("--min-step", type=float, default=0.25,
                        help="floor of the drive in gain / metre, metres")
    parser.add_argument("--min-gain", type=float, default=0.01,
                        help="a pose that would gain less is not worth taking")
    parser.add_argument("--resolved", type=float, default=0.05,
                        help="a change is resolved when its residual is below this")
    args = parser.parse_args(argv)

    engine = deltaseek.Engine.from_scene_folder(args.scene)
    candidates = engine.candidate_poses()

    # The paper's check: admissible chassis poses per change.
    chassis = engine.score_changes(candidates.chassis)
    counts = chassis.admissible().sum(axis=1)
    print(f"{engine.scene_name} chassis admissible counts: "
          f"{' '.join(str(c) for c in counts)} of {chassis.poses}")

    # Every candidate camera pose, with the base position it is taken from.
    poses = np.concatenate([candidates.chassis, candidates.wrist])
    base = np.concatenate([candidates.chassis_base_pose, candidates.wrist_base_pose])
    xy = candidates.base_poses[base, :2]
    names = ["chassis"] * len(candidates.chassis) + \
        [f"wrist/{engine.postures[p]}" for p in candidates.wrist_posture]
    model = resolution(engine.score_changes(poses).visibility())  # changes x poses

    budget = engine.budget if args.budget is None else args.budget
    position = engine.start if engine.start is not None else candidates.start
    residual = np.ones(len(engine.change_ids))
    driven, visited = 0.0, np.zeros(len(poses), dtype=bool)
    print(f"{len(poses)} candidate poses, {len(residual)} changes, budget {budget:.1f} m")
    step_number = 0
    while True:
        drive = engine.distances(position, xy)  # +inf where unreachable
        gain = residual @ model  # expected reduction of the residual, summed
        eligible = (~visited) & (gain >= args.min_gain) & (driven + drive <= budget)
        if not eligible.any() or np.all(residual < args.resolved):
            break
        score = np.where(eligible, gain / np.maximum(drive, args.min_step), -np.inf)
        best = int(np.argmax(score))
        # Drive there and observe: score the pose reached (one pose, one call).
        observed = engine.score_changes(poses[best])
        seen = resolution(observed.visibility()[:, 0])
        residual *= 1.0 - seen
        visited[best] = True
        driven += drive[best]
        position = xy[best]
        step_number += 1
        detected = [engine.change_ids[c] for c in np.flatnonzero(observed.admissible()[:, 0])]
        print(f"step {step_number}: pose {best} ({names[best]}) at "
              f"({position[0]:.2f}, {position[1]:.2f}), drive {drive[best]:.2f} m, "
              f"total {driven:.2f} m, gain {gain[best]:.3f}, sees {', '.join(detected) or 'nothing'}")
    resolved = int(np.count_nonzero(residual < args.resolved))
    print(f"done: {step_number} poses, {driven:.2f} of {budget:.1f} m driven, "
          f"{resolved} of {len(residual)} changes resolved")
    return 0


if __name__ == "__main__":
    sys.exit(main())
