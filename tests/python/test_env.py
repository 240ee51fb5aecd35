"""spotkick.PenaltyEnv: the Gymnasium-style API over one episode."""

import numpy as np
import pytest

import spotkick
from conftest import ORACLE_EMPTY_GOAL, SCENARIOS


def play(env, policy, seed):
    obs, info = env.reset(seed=seed)
    steps, total = 0, 0.0
    while True:
        obs, reward, terminated, truncated, info = env.step(policy(obs))
        total += reward
        steps += 1
        if terminated or truncated:
            return obs, total, terminated, truncated, info, steps


def test_the_kicker_env_ends_with_the_episodes_result_and_the_goal_reward(scenario_file):
    path = scenario_file("oracle", ORACLE_EMPTY_GOAL)
    env = spotkick.PenaltyEnv(path, role="kicker")
    obs, total, terminated, truncated, info, steps = play(env, lambda o: {"aim_y": 0.5}, 3)
    assert terminated and not truncated
    assert info["outcome"] == "goal" and total == 1.0
    assert info["aim"][0] == 0.5 and info["crossing"][0] > 0.0
    # The same seed stepped without the env, aim for aim, is the same episode.
    direct = spotkick.Episode(spotkick.load_scenario(path), 3, kicker=lambda o: {"aim_y": 0.5})
    assert direct.run() == info["result"]
    assert steps + 1 == info["trace_len"]  # reset's tick, then one per step
    assert {"percepts", "odometry", "state"} <= set(obs)
    with pytest.raises(RuntimeError):
        env.step(None)


def test_the_keeper_env_rewards_the_keeper_when_the_kicker_misses_it(scenario_file):
    path = scenario_file("mirror", "keeper: {policy: static}\nperception: {source: oracle}\n")
    env = spotkick.PenaltyEnv(path, role="keeper")
    for seed in range(3):
        def mirror(obs):
            return {"target_y": obs["ball_position_m"][1]}

        _, total, terminated, truncated, info, _ = play(env, mirror, seed)
        assert terminated or truncated
        expected = {"goal": -1.0, "save": 1.0, "miss": 1.0, "out": 1.0, "timeout": 1.0}
        assert total == expected[info["outcome"]]
    assert env.observation_space["type"] == "dict"
    assert "target_y" in env.action_space


def test_image_observations_are_the_kickers_frames_and_bad_arguments_are_refused():
    path = str(SCENARIOS / "no_keeper.yaml")
    scenario = spotkick.load_scenario(path, camera={"model": "ideal"}, time_limit_s=3)
    env = spotkick.PenaltyEnv(scenario, observation="image")
    obs, _ = env.reset(seed=1)
    assert obs.shape == tuple(env.observation_space["shape"]) == (240, 320, 3)
    assert obs.dtype == np.uint8 and obs.flags.writeable  # a copy the caller owns
    obs2, *_ = env.step(None)
    assert not np.array_equal(obs, obs2)  # the robot moved its head or walked
    with pytest.raises(ValueError):
        spotkick.PenaltyEnv(scenario, role="referee")
    with pytest.raises(ValueError):
        spotkick.PenaltyEnv(scenario, role="keeper")  # no keeper here
