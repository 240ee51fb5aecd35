"""A Gymnasium-style environment around one penalty episode (the Gymnasium API by
convention: reset and step return what gymnasium.Env's do; no dependency on it)."""

import numpy as np

from . import _spotkick

# The kicker's terminal reward by outcome; the keeper's is its negative. A timeout ends
# the episode as truncated (the 60 s limit), an error as terminated with reward 0.
KICKER_REWARD = {"goal": 1.0, "save": -1.0, "miss": -1.0, "out": -1.0, "timeout": -1.0,
                 "error": 0.0, "stopped": 0.0}


class _Relay:
    """The policy inside the episode: hands over the action the environment was given and
    keeps the observation it was called with."""

    def __init__(self, rate_hz=None):
        self.action = None
        self.last_observation = None
        if rate_hz is not None:
            self.rate_hz = rate_hz

    def __call__(self, observation):
        self.last_observation = observation
        return self.action


class PenaltyEnv:
    """One penalty episode as an environment.

    ROLE "kicker": the action steers the shipped behaviour ({"aim_y": m}) or replaces its
    requests ({"walk": (vx, vy, omega)}, {"kick": "left"|"right", "strength": s},
    {"stand": True}, {"head": (pan, tilt)}); None leaves the behaviour alone.
    ROLE "keeper": {"target_y": m} along its line, {"dive": "left"|"right"} or
    {"dive_y": m}, {"get_up": True}; None stands still.
    OBSERVATION "percepts": the role's observation dict (the kicker's percepts in the robot
    frame, odometry, state; the keeper's view of the ball, field frame); "image": the
    kicker's head-camera frame (HxWx3 uint8; the kicker role only).
    One step is one control tick (the scenario's camera rate). REWARD_SHAPING, when given, is
    a function (obs, info) -> float added every step.
    """

    metadata = {"render_modes": []}

    def __init__(self, scenario, role="kicker", observation="percepts", reward_shaping=None):
        if role not in ("kicker", "keeper"):
            raise ValueError("role: 'kicker' or 'keeper', got %r" % (role,))
        if observation not in ("percepts", "image"):
            raise ValueError("observation: 'percepts' or 'image', got %r" % (observation,))
        if role == "keeper" and observation == "image":
            raise ValueError("observation='image' is the kicker's head camera; a Python "
                             "keeper sees the ball as the scripted keepers do (observation="
                             "'percepts')")
        if isinstance(scenario, str) or hasattr(scenario, "__fspath__"):
            from . import load_scenario
            scenario = load_scenario(scenario)
        self.scenario = scenario
        self.role = role
        self.observation_kind = observation
        self.reward_shaping = reward_shaping
        if role == "keeper" and scenario.keeper_policy == "none":
            raise ValueError("the scenario %s has no keeper (keeper: none)" % scenario.name)
        h, w, c = scenario.image_shape
        if observation == "image":
            self.observation_space = {"shape": (h, w, c), "dtype": "uint8", "low": 0, "high": 255}
        elif role == "kicker":
            self.observation_space = {
                "type": "dict", "keys": ["time_s", "percepts", "odometry", "velocity",
                                         "kicking", "kicks_done", "fallen", "signal", "state"],
                "percepts": "ball, left_post, right_post, unknown_post, keeper: "
                            "{seen, x_m, y_m, ...} in the robot frame"}
        else:
            self.observation_space = {
                "type": "dict", "keys": ["time_s", "ball_position_m", "ball_velocity_mps",
                                         "kicker_xy_m", "keeper_y_m", "reach_y_m",
                                         "goal_line_x_m", "goal_half_width_m", "spot_m",
                                         "ball_radius_m", "side_speed_mps", "down", "lying",
                                         "play_decided"]}
        if role == "kicker":
            self.action_space = {
                "type": "dict or None",
                "aim_y": {"shape": (), "dtype": "float64", "low": -2.0, "high": 2.0,
                          "unit": "m along the goal line, + toward the left post"},
                "walk": {"shape": (3,), "dtype": "float64",
                         "unit": "vx m/s, vy m/s, omega rad/s (clamped by the gait)"},
                "kick": {"values": ["left", "right"]},
                "strength": {"shape": (), "dtype": "float64", "low": 0.3, "high": 1.0},
                "stand": {"dtype": "bool"},
                "head": {"shape": (2,), "dtype": "float64", "unit": "pan, tilt rad"}}
        else:
            self.action_space = {
                "type": "dict or None",
                "target_y": {"shape": (), "dtype": "float64", "unit": "m along the goal line"},
                "dive": {"values": ["left", "right"]},
                "dive_y": {"shape": (), "dtype": "float64", "unit": "m along the goal line"},
                "max_speed_mps": {"shape": (), "dtype": "float64", "low": 0.0},
                "get_up": {"dtype": "bool"}}
        self._episode = None
        self._relay = None
        self._seed_sequence = 0

    def _observe(self, tick_obs):
        if self.observation_kind == "image":
            image = tick_obs["image"]
            return None if image is None else np.array(image)  # a copy that outlives the tick
        return self._relay.last_observation

    def reset(self, seed=None, options=None):
        """Starts a new episode (SEED: its seed; None: the next of 0, 1, 2, ...) and runs its
        first control tick with no action; returns (observation, info)."""
        if seed is None:
            seed = self._seed_sequence
        self._seed_sequence = int(seed) + 1
        if self.role == "kicker":
            self._relay = _Relay()
            self._episode = _spotkick.Episode(self.scenario, int(seed), kicker=self._relay,
                                              render=self.observation_kind == "image")
        else:
            self._relay = _Relay(rate_hz=self.scenario.camera_rate_hz)
            self._episode = _spotkick.Episode(self.scenario, int(seed), keeper=self._relay)
        tick = self._episode.step()
        return self._observe(tick), {"seed": int(seed), "state": tick["state"]}

    def step(self, action):
        """Holds ACTION for one control tick; returns (obs, reward, terminated, truncated,
        info). The final info holds the episode's result under "result" (and its outcome,
        crossing, ... at the top level)."""
        if self._episode is None:
            raise RuntimeError("call reset() first")
        if self._episode.done:
            raise RuntimeError("the episode is over: call reset()")
        self._relay.action = action
        tick = self._episode.step()
        obs = self._observe(tick)
        info = {"time_s": tick["time_s"], "state": tick["state"]}
        reward = 0.0
        terminated = truncated = False
        if self._episode.done:
            result = self._episode.result
            info.update(result)
            info["result"] = result
            outcome = result["outcome"]
            reward = KICKER_REWARD.get(outcome, 0.0)
            if self.role == "keeper":
                reward = -reward
            truncated = outcome == "timeout"
            terminated = not truncated
        if self.reward_shaping is not None:
            reward += float(self.reward_shaping(obs, info))
        return obs, reward, terminated, truncated, info

    @property
    def episode(self):
        """The underlying spotkick.Episode (for its image, truth and result)."""
        return self._episode
