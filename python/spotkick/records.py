"""Batches of episodes and their statistics: the records are episodes.jsonl's lines."""

import json
import os
import shutil
import tempfile

import numpy as np

from . import _spotkick

# Names for the components of the result's fixed-length arrays (the rest get _0, _1, ...).
_AXES = {
    "crossing": ("y", "z"),
    "aim": ("y", "z"),
    "ball_end": ("x", "y", "z"),
    "keeper_at_shot": ("x", "y"),
}


class Records(list):
    """Episode records (dicts, one per episodes.jsonl line, in scenario then index order);
    ``.array`` is the same as a numpy structured array (see to_array)."""

    @property
    def array(self):
        return to_array(self)


def batch(scenarios, episodes=100, jobs=1, seed=1, out_dir=None, behavior="", params="",
          profile="", camera="", progress=False):
    """Runs EPISODES seeded episodes of each scenario file on JOBS worker threads, as
    ``spotkick batch`` does (same seeds, same lines), and returns their Records.

    OUT_DIR keeps episodes.jsonl and the summaries (resumable, as the CLI's); None uses a
    temporary folder removed afterwards. BEHAVIOR, PARAMS, PROFILE and CAMERA are the CLI's
    overrides (--behavior, --params, --profile, --camera). Policies registered from Python
    serve these episodes (they run on threads of this process)."""
    if isinstance(scenarios, (str, os.PathLike)):
        scenarios = [scenarios]
    scenarios = [str(s) for s in scenarios]
    folder = out_dir if out_dir is not None else tempfile.mkdtemp(prefix="spotkick-batch-")
    try:
        _spotkick._batch(scenarios, int(episodes), int(jobs), int(seed), str(folder),
                         behavior, params, str(profile), camera, progress)
        with open(os.path.join(folder, "episodes.jsonl"), encoding="utf-8") as f:
            lines = [json.loads(line) for line in f if line.strip()]
    finally:
        if out_dir is None:
            shutil.rmtree(folder, ignore_errors=True)
    lines.sort(key=lambda r: (r["scenario"], r["index"]))
    return Records(lines)


def stats(records):
    """The rates with Wilson 95% intervals, median time to shot, ... per scenario: what
    ``spotkick stats --json`` prints for the same lines (a list of dicts, or Records),
    except that gaps in the indices are allowed (one shard's records have them, as a
    sharded batch's own summary allows); duplicates are refused."""
    return _spotkick._stats([json.dumps(r) for r in records])


def _schema(records):
    """{key: None (a scalar) | int (a list of that length) | dict (nested)} over RECORDS, in
    first-seen key order; the provenance (one per experiment, not per episode) is left out."""
    schema = {}

    def fold(into, record):
        for key, value in record.items():
            if isinstance(value, dict):
                sub = into.get(key)
                if not isinstance(sub, dict):
                    sub = into[key] = {}
                fold(sub, value)
            elif isinstance(value, list):
                if not isinstance(into.get(key), dict):
                    into[key] = max(len(value), into.get(key) or 0)
            else:
                into.setdefault(key, None)

    for r in records:
        fold(schema, {k: v for k, v in r.items() if k != "provenance"})
    return schema


def _columns(record, schema, prefix=""):
    """(name, value) leaves of RECORD under SCHEMA: nested dicts joined with '_', lists split
    by axis (crossing_y, ball_end_x, ...; else _0, _1); what a record lacks is None."""
    record = record if isinstance(record, dict) else {}
    for key, kind in schema.items():
        name = prefix + key
        value = record.get(key)
        if isinstance(kind, dict):
            yield from _columns(value, kind, name + "_")
        elif isinstance(kind, int):
            axes = _AXES.get(name, tuple(str(i) for i in range(kind)))
            items = value if isinstance(value, list) else []
            for i, axis in enumerate(axes[:kind]):
                yield name + "_" + axis, items[i] if i < len(items) else None
        else:
            yield name, value


def _dtype_of(name, values):
    present = [v for v in values if v is not None]
    if not present:
        return np.float64
    if all(isinstance(v, bool) for v in present):
        return np.bool_
    if all(isinstance(v, int) and not isinstance(v, bool) for v in present):
        if len(present) == len(values):
            return np.uint64 if name == "seed" else np.int64
        return np.float64  # a missing integer is NaN
    if all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in present):
        return np.float64
    return "U%d" % max(1, max(len(str(v)) for v in present))


def to_array(records):
    """A numpy structured array, one row per record: numbers (None as NaN), booleans and
    strings; nested fields flattened (keeper_reaction_s, crossing_y, ball_end_x, ...)."""
    schema = _schema(records)
    rows = [dict(_columns(r, schema)) for r in records]
    names = list(rows[0]) if rows else []
    dtypes = [(n, _dtype_of(n, [row.get(n) for row in rows])) for n in names]
    out = np.zeros(len(rows), dtype=dtypes)
    for i, row in enumerate(rows):
        for name, dtype in dtypes:
            value = row.get(name)
            if value is None:
                value = np.nan if dtype == np.float64 else (False if dtype == np.bool_ else "")
            out[i][name] = value
    return out
