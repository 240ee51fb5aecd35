"""Keeper and kicker policies written in Python, inside C++ episodes and batches."""

import spotkick
from conftest import ORACLE_EMPTY_GOAL, SCENARIOS


class StandAt:
    """A keeper that side-steps to Y and stays there."""

    def __init__(self, y):
        self.y = y
        self.calls = 0

    def __call__(self, obs):
        self.calls += 1
        return {"target_y": self.y}


def paper_kicker_against(keeper, seeds):
    # The paper's kicker (default table, widest gap) on the ideal camera, against KEEPER.
    scenario = spotkick.load_scenario(str(SCENARIOS / "keeper_static_centre.yaml"),
                                      camera={"model": "ideal"})
    results = []
    for seed in seeds:
        ep = spotkick.Episode(scenario, seed, keeper=keeper)
        results.append(ep.run())
    return results


def test_a_keeper_standing_left_makes_the_paper_kicker_shoot_right_and_vice_versa():
    for y, sign in ((0.5, -1.0), (-0.5, 1.0)):
        keeper = StandAt(y)
        results = paper_kicker_against(keeper, seeds=(1, 2, 3))
        for r in results:
            assert r["crossing"] is not None, r
            assert r["crossing"][0] * sign > 0.0, (y, r["crossing"])
            assert abs(r["keeper_at_shot"][1] - y) < 0.05, r["keeper_at_shot"]
        # Asked at its rate (30 Hz) of simulated time, not every physics step.
        total_s = sum(r["sim_time_s"] for r in results)
        assert abs(keeper.calls - 30.0 * total_s) < 3 * 30, (keeper.calls, total_s)


def test_a_python_exception_ends_that_episode_in_error_naming_it(scenario_file):
    def flaky(obs):
        if obs["time_s"] > 1.0:
            raise ValueError("my keeper broke")
        return None

    scenario = spotkick.load_scenario(scenario_file(
        "static", "keeper: {policy: static}\nperception: {source: oracle}\n"))
    r = spotkick.Episode(scenario, 1, keeper=flaky).run()
    assert r["outcome"] == "error"
    assert "Python ValueError: my keeper broke" in r["error"], r["error"]
    assert 1.0 < r["sim_time_s"] < 1.1
    # A bad action is an error of that episode too, naming the key and what is allowed.
    r = spotkick.Episode(scenario, 1, keeper=lambda obs: {"jump": True}).run()
    assert r["outcome"] == "error"
    assert "unknown action key 'jump' (target_y, dive, dive_y" in r["error"], r["error"]
    r = spotkick.Episode(scenario, 1, kicker=lambda obs: {"kick": "middle"}).run()
    assert "action key 'kick': 'left' or 'right', got 'middle'" in r["error"], r["error"]


def test_the_kickers_aim_action_steers_the_shipped_behaviour(scenario_file):
    scenario = spotkick.load_scenario(scenario_file("oracle", ORACLE_EMPTY_GOAL))
    for aim in (0.8, -0.8):
        seen = []

        def aimer(obs):
            seen.append(obs)
            return {"aim_y": aim}

        r = spotkick.Episode(scenario, 2, kicker=aimer).run()
        assert r["aim"][0] == aim
        assert r["crossing"][0] * aim > 0.0, r["crossing"]
        assert seen[0]["state"] == "" and seen[-1]["state"].startswith("q")
        assert {"percepts", "odometry", "signal", "kicking"} <= set(seen[0])


def test_a_kicker_that_only_stands_never_shoots(scenario_file):
    scenario = spotkick.load_scenario(scenario_file("still", "time_limit_s: 4\n" + ORACLE_EMPTY_GOAL))
    ep = spotkick.Episode(scenario, 1, kicker=lambda obs: {"stand": True}, keep_trace=True)
    r = ep.run()
    assert r["outcome"] == "timeout" and r["time_to_shot_s"] is None
    assert all(line["request"]["kind"] == "stand" for line in ep.trace)


class Mirror:
    """Registered by name: follows the ball's y (one instance per episode)."""

    first_calls = []  # the time of each instance's first call

    def __init__(self):
        self.called = False

    def __call__(self, obs):
        if not self.called:
            self.called = True
            Mirror.first_calls.append(obs["time_s"])
        return {"target_y": max(-obs["reach_y_m"], min(obs["reach_y_m"], obs["ball_position_m"][1]))}


def test_registered_policies_serve_scenarios_and_batches(scenario_file):
    spotkick.register_keeper_policy("py_mirror", Mirror)
    assert "py_mirror" in spotkick.keeper_policy_names()
    path = scenario_file("mirrored", "keeper: {policy: py_mirror}\nperception: {source: oracle}\n")
    records = spotkick.batch([path], episodes=4, jobs=2, seed=5)
    # A fresh keeper per episode (on two threads), each first asked at its episode's start.
    assert len(Mirror.first_calls) == 4 and max(Mirror.first_calls) < 0.01, Mirror.first_calls
    assert [r["index"] for r in records] == [0, 1, 2, 3]
    assert all(r["keeper"]["policy"] == "py_mirror" for r in records)
    assert all(r["outcome"] in ("goal", "save", "miss", "out", "timeout") for r in records)
    # The same episodes on one thread: the same lines but their wall time.
    again = spotkick.batch([path], episodes=4, jobs=1, seed=5)
    strip = lambda rs: [{k: v for k, v in r.items() if k != "wall_s"} for r in rs]
    assert strip(records) == strip(again)
