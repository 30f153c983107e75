"""deltaseek: exact visibility of scene changes from camera poses, drivable distances
and route planning, as a scoring backend for view planners (docs/python.md).

    import deltaseek
    engine = deltaseek.Engine.from_scene_folder(deltaseek.default_scene_dir())
    counts = engine.score_changes(engine.candidate_poses().chassis)
    print(counts.admissible().sum(axis=1))   # [30 23  0  0 10 14 16 29]
"""

import os as _os

try:
    import numpy as _numpy  # noqa: F401  (the module's arrays are numpy arrays)
except ImportError as _error:
    raise ImportError(
        f"deltaseek needs numpy (apt-get install python3-numpy): {_error}") from _error

from . import _install


def _use_installed_scenes() -> None:
    # An installed package finds the installed share/deltaseek through
    # DELTASEEK_DATA_DIR (set here for this process and its children) unless the
    # user set it; the build tree leaves it alone.
    if _os.environ.get("DELTASEEK_DATA_DIR") or _install.DATA_DIR is None:
        return
    here = _os.path.dirname(_os.path.abspath(__file__))
    data = _os.path.normpath(_os.path.join(here, _install.DATA_DIR))
    if _os.path.isdir(_os.path.join(data, "hall_b")):
        _os.environ["DELTASEEK_DATA_DIR"] = data


_use_installed_scenes()

from ._core import *  # noqa: E402,F401,F403
from ._core import __version__  # noqa: E402,F401


def _name_types_deltaseek() -> None:
    # The classes live in deltaseek._core; they print as deltaseek.X, where users
    # import them from ("deltaseek.ArgumentError: pose: 99999 is out of range ...").
    from . import _core
    for _value in vars(_core).values():
        if isinstance(_value, type) and _value.__module__ == _core.__name__:
            _value.__module__ = __name__


_name_types_deltaseek()

