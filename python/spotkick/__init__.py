"""spotkick: a penalty-kick bench for kid-size humanoid robots, from Python.

    import spotkick
    scenario = spotkick.load_scenario("assets/scenarios/no_keeper.yaml")
    ep = spotkick.Episode(scenario, 7)
    while not ep.done:
        obs = ep.step()          # time_s, image, percepts, truth, state, letter
    print(ep.result["outcome"])  # the fields of `spotkick run ... --json`

Policies written in Python (a keeper or a kicker: a callable from an observation dict to
an action dict), a Gymnasium-style environment (PenaltyEnv), batches and statistics: see
docs/python.md. The C++ core steps with the GIL released.
"""

import json as _json
import os as _os


def _installed_assets():
    # Installed, the package is <prefix>/lib/pythonX.Y/dist-packages/spotkick and the assets
    # <prefix>/share/spotkick/assets: found from here, so a relocated prefix works too (the
    # C++ core would look next to the running program, the Python interpreter).
    here = _os.path.dirname(_os.path.abspath(__file__))
    assets = _os.path.join(here, "..", "..", "..", "..", "share", "spotkick", "assets")
    return _os.path.normpath(assets) if _os.path.isdir(assets) else None


if "SPOTKICK_ASSETS" not in _os.environ:
    _assets = _installed_assets()
    if _assets:
        _os.environ["SPOTKICK_ASSETS"] = _assets

from ._spotkick import (  # noqa: E402  # noqa: F401  (the public names)
    Episode,
    InputError,
    Scenario,
    __version__,
    asset_dir,
    episode_seed,
    git_describe,
    keeper_policy_names,
    kicker_policy_names,
    register_keeper_policy,
    register_kicker_policy,
)
from . import _spotkick  # noqa: E402
from .env import PenaltyEnv  # noqa: E402,F401
from .records import Records, batch, stats, to_array  # noqa: E402,F401


def load_scenario(path, **overrides):
    """Loads the scenario file PATH and everything it names.

    OVERRIDES are scenario keys folded into the file's own, mappings key by key, e.g.
    ``load_scenario(p, perception={"source": "oracle"}, keeper={"policy": "none"})``; they
    are checked as the file's keys are (spotkick.InputError names the file, line, key and
    value).
    """
    return _spotkick._load_scenario(str(path), _json.dumps(overrides) if overrides else "")
