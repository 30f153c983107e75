"""examples/python/view_planner.py runs, prints the Hall B counts first and plans
within its budget."""

import os
import re
import subprocess
import sys

import pytest

from conftest import SOURCE_DIR

EXAMPLE = SOURCE_DIR / "examples" / "python" / "view_planner.py"


@pytest.mark.parametrize("budget", [25.0, 3.0])
def test_view_planner_example(budget):
    out = subprocess.run([sys.executable, str(EXAMPLE), "--budget", str(budget)],
                         check=True, capture_output=True, text=True,
                         env=dict(os.environ)).stdout
    lines = out.splitlines()
    assert lines[0] == "hall_b chassis admissible counts: 30 23 0 0 10 14 16 29 of 240"
    assert lines[1] == f"1440 candidate poses, 8 changes, budget {budget:.1f} m"
    steps = [line for line in lines if line.startswith("step ")]
    assert len(steps) >= 2
    totals = [float(re.search(r"total ([0-9.]+) m", s).group(1)) for s in steps]
    assert totals == sorted(totals) and totals[-1] <= budget
    done = re.fullmatch(r"done: (\d+) poses, ([0-9.]+) of ([0-9.]+) m driven, "
                        r"(\d+) of 8 changes resolved", lines[-1])
    assert done and int(done.group(1)) == len(steps)
    assert float(done.group(2)) == totals[-1]
    resolved = int(done.group(4))
    # Hall B: the whole budget resolves every change; 3 m leaves some unresolved.
    assert resolved == 8 if budget == 25.0 else 1 <= resolved < 8
