"""Fixtures of the deltaseek Python tests: the module from PYTHONPATH (ctest sets it to
the build tree's python/ folder), one Hall B engine for the whole session, the CLI."""

import os
import pathlib

import numpy as np
import pytest

import deltaseek

SOURCE_DIR = pathlib.Path(__file__).resolve().parents[2]
HALL_B_CHASSIS = [30, 23, 0, 0, 10, 14, 16, 29]


@pytest.fixture(scope="session")
def engine():
    return deltaseek.Engine.from_scene_folder(deltaseek.default_scene_dir())


@pytest.fixture(scope="session")
def poses(engine):
    return engine.candidate_poses()


@pytest.fixture(scope="session")
def cli():
    path = os.environ.get("DELTASEEK_CLI")
    if not path:
        pytest.skip("DELTASEEK_CLI not set (ctest sets it)")
    return path


def matrices_to_quaternions(matrices):
    """(N, 4, 4) world_from_camera to (N, 7) x y z qx qy qz qw (Shepperd's method)."""
    out = np.empty((len(matrices), 7))
    for i, m in enumerate(matrices):
        r = m[:3, :3]
        trace = np.trace(r)
        if trace > 0:
            s = 2.0 * np.sqrt(trace + 1.0)
            q = [(r[2, 1] - r[1, 2]) / s, (r[0, 2] - r[2, 0]) / s, (r[1, 0] - r[0, 1]) / s,
                 0.25 * s]
        else:
            k = int(np.argmax(np.diag(r)))
            a, b = (k + 1) % 3, (k + 2) % 3
            s = 2.0 * np.sqrt(1.0 + r[k, k] - r[a, a] - r[b, b])
            q = [0.0, 0.0, 0.0, (r[b, a] - r[a, b]) / s]
            q[k] = 0.25 * s
            q[a] = (r[a, k] + r[k, a]) / s
            q[b] = (r[b, k] + r[k, b]) / s
        out[i, :3] = m[:3, 3]
        out[i, 3:] = q
    return out
