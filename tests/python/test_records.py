"""spotkick.batch, stats and to_array against the CLI's batch and stats."""

import json

import numpy as np

import spotkick
from conftest import cli_json, run_cli


def test_batch_records_are_the_clis_episode_lines_and_stats_its_summary(scenario_file, tmp_path):
    a = scenario_file("oracle_a", "keeper: {script: none}\nperception: {source: oracle}\n")
    b = scenario_file("oracle_b", "keeper: {script: sway}\nperception: {source: oracle}\n")
    records = spotkick.batch([a, b], episodes=3, jobs=2, seed=11)
    out = tmp_path / "cli"
    run_cli("batch", a, b, "--episodes", 3, "--jobs", 2, "--seed", 11, "--out", out)
    lines = [json.loads(l) for l in (out / "episodes.jsonl").read_text().splitlines()]
    lines.sort(key=lambda r: (r["scenario"], r["index"]))
    strip = lambda rs: [{k: v for k, v in r.items() if k != "wall_s"} for r in rs]
    assert strip(records) == strip(lines)
    assert [(r["scenario"], r["index"]) for r in records] == [
        ("oracle_a", 0), ("oracle_a", 1), ("oracle_a", 2),
        ("oracle_b", 0), ("oracle_b", 1), ("oracle_b", 2)]
    # The statistics are the CLI's on the same lines.
    assert spotkick.stats(records) == cli_json("stats", out / "episodes.jsonl")
    s = spotkick.stats(records)["scenarios"]
    assert [x["scenario"] for x in s] == ["oracle_a", "oracle_b"]
    assert [x["episodes"] for x in s] == [3, 3]
    assert s[0]["goal"]["count"] == sum(r["outcome"] == "goal" for r in records[:3])


def test_records_as_a_structured_array_keep_every_field():
    records = [
        {"scenario": "x", "index": 0, "seed": 2**63 + 5, "outcome": "goal", "crossing": [0.5, 0.1],
         "time_to_shot_s": 8.5, "keeper": {"policy": "dive", "reaction_s": None, "dived": False},
         "provenance": {"code": "abc"}},
        {"scenario": "x", "index": 1, "seed": 7, "outcome": "timeout", "crossing": None,
         "time_to_shot_s": None, "keeper": {"policy": "dive", "reaction_s": 0.25, "dived": True},
         "provenance": {"code": "abc"}},
    ]
    arr = spotkick.Records(records).array
    assert arr.dtype.names == ("scenario", "index", "seed", "outcome", "crossing_y", "crossing_z",
                               "time_to_shot_s", "keeper_policy", "keeper_reaction_s",
                               "keeper_dived")
    assert arr["seed"].dtype == np.uint64 and arr["seed"][0] == 2**63 + 5
    assert arr["crossing_y"][0] == 0.5 and np.isnan(arr["crossing_y"][1])
    assert np.isnan(arr["keeper_reaction_s"][0]) and arr["keeper_reaction_s"][1] == 0.25
    assert list(arr["keeper_dived"]) == [False, True]
    assert list(arr["outcome"]) == ["goal", "timeout"]
