"""spotkick.Episode and load_scenario against the CLI and the C++ core."""

import numpy as np
import pytest

import spotkick
from conftest import ORACLE_EMPTY_GOAL, SCENARIOS, cli_json


def test_a_stepped_episode_gives_run_jsons_result_field_for_field():
    scenario = spotkick.load_scenario(str(SCENARIOS / "no_keeper.yaml"))
    ep = spotkick.Episode(scenario, 7)
    ticks = 0
    while not ep.done:
        ep.step()
        ticks += 1
    expected = cli_json("run", SCENARIOS / "no_keeper.yaml", "--seed", 7)
    assert ep.result == expected
    assert ep.result["trace_len"] == ticks  # one trace line per step, the last one included


def test_observations_carry_the_frame_percepts_truth_and_state():
    scenario = spotkick.load_scenario(str(SCENARIOS / "no_keeper.yaml"), camera={"model": "ideal"})
    ep = spotkick.Episode(scenario, 1)
    times, seen = [], 0
    for _ in range(60):
        obs = ep.step()
        times.append(obs["time_s"])
        seen += obs["percepts"]["ball"]["seen"]
    image = obs["image"]
    assert image.shape == scenario.image_shape == (240, 320, 3)
    assert image.dtype == np.uint8 and not image.flags.writeable
    assert image.std() > 5.0  # a rendered field, not a blank buffer
    # One control tick each: the camera's 30 Hz.
    assert np.allclose(np.diff(times), 1.0 / 30.0, atol=2e-3)
    assert seen > 30  # it looks at the ball most of the time
    ball = obs["percepts"]["ball"]
    truth = obs["truth"]
    # The percept is the ball in the robot frame: the truth seen from the kicker.
    bx, by, _ = truth["ball_position_m"]
    kx, ky = truth["kicker_xy_m"]
    yaw = truth["kicker_yaw_rad"]
    dx, dy = bx - kx, by - ky
    rel = (np.cos(yaw) * dx + np.sin(yaw) * dy, -np.sin(yaw) * dx + np.cos(yaw) * dy)
    if ball["seen"]:
        assert abs(ball["x_m"] - rel[0]) < 0.1 and abs(ball["y_m"] - rel[1]) < 0.1
    assert obs["state"].startswith("q")
    assert truth["keeper_xy_m"] is None  # no keeper here


def test_an_oracle_episode_renders_nothing_unless_asked():
    scenario = spotkick.load_scenario(str(SCENARIOS / "no_keeper.yaml"),
                                      perception={"source": "oracle"})
    assert scenario.percept_source == "oracle"
    assert spotkick.Episode(scenario, 1).step()["image"] is None
    assert spotkick.Episode(scenario, 1, render=True).step()["image"].shape == (240, 320, 3)


def test_run_and_step_agree_and_stepping_after_the_end_changes_nothing(scenario_file):
    scenario = spotkick.load_scenario(scenario_file("oracle", ORACLE_EMPTY_GOAL))
    stepped = spotkick.Episode(scenario, 4)
    while not stepped.done:
        stepped.step()
    ran = spotkick.Episode(scenario, 4).run()
    assert ran == stepped.result
    assert ran["outcome"] == "goal"
    stepped.step()
    assert stepped.result == ran


def test_overrides_are_checked_like_the_files_own_keys():
    path = str(SCENARIOS / "no_keeper.yaml")
    with pytest.raises(spotkick.InputError) as bad:
        spotkick.load_scenario(path, keeper={"policy": "goalie9000"})
    assert "no_keeper.yaml with overrides" in str(bad.value)
    assert "unknown keeper policy 'goalie9000'" in str(bad.value)
    with pytest.raises(spotkick.InputError) as bad:
        spotkick.load_scenario(path, camera={"rate_hz": -3})
    assert "rate_hz" in str(bad.value) and "-3" in str(bad.value)
    with pytest.raises(spotkick.InputError) as bad:
        spotkick.load_scenario(path, no_such_key=1)
    assert "no_such_key" in str(bad.value)
    with pytest.raises(spotkick.InputError) as bad:
        spotkick.load_scenario(str(SCENARIOS / "missing.yaml"))
    assert "missing.yaml" in str(bad.value)
    # The name stays the file's (results are keyed by it).
    assert spotkick.load_scenario(path, time_limit_s=5).name == "no_keeper"
