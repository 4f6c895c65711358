"""A study's scene overrides checked by `packsim check` before any job is scheduled.

Each distinct resolved scene of the study (one per variant, size and point of grid.sweep;
seeds differ only in run.seed) goes through `packsim check`. packsim stops at the first bad key and names it, so
that key is taken out and the scene checked again, until it passes or the error names no key
of the study: every bad key is reported at once, with the runs it affects.
"""
import re
from pathlib import Path
import subprocess

import studylib

# packsim names the offending key as "--set KEY: ..." or "scene: KEY: ..." (engine/scene/scene.cpp).
NAMED_KEY = re.compile(r"(?:--set |scene: )(?P<key>[A-Za-z_][A-Za-z0-9_.]*):")


def distinct_scenes(study):
    """[(where, --set arguments)] for one seed of each variant, size and swept point."""
    seen, out = set(), []
    for variant, point, d_um, seed in studylib.runs(study):
        key = (variant, d_um, studylib.run_subdir(d_um, 0, None, point))
        if key in seen:
            continue
        seen.add(key)
        where = f"{d_um} µm" if variant is None else f"variant {variant} at {d_um} µm"
        if point:
            where += " with " + ", ".join(f"{k} = {studylib.format_value(v)}" for k, v in point)
        out.append((where, studylib.set_arguments(study, d_um, seed, variant, point)))
    return out


def _check(packsim, scene, args):
    cmd = [packsim, "check", scene]
    for a in args:
        cmd += ["--set", a]
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode == 0:
        return None
    lines = [line for line in r.stderr.splitlines() if line.strip()] or [f"exit status {r.returncode}"]
    return lines[-1].removeprefix("packsim: error: ")


def scene_errors(packsim, scene, args):
    """Every message packsim gives for one resolved scene (empty when it passes)."""
    messages, args = [], list(args)
    while (message := _check(packsim, scene, args)) is not None:
        messages.append(message)
        m = NAMED_KEY.search(message)
        keys = [a.split("=", 1)[0] for a in args]
        if not m or m["key"] not in keys[2:]:  # not one of the study's own keys: stop here
            break
        del args[keys.index(m["key"])]
    return messages


def study_errors(packsim, study, root="."):
    """Messages `problem (at sizes ...)` for the whole study, each problem once. The study's
    scene path is relative to the repository root `root`."""
    where_by_message = {}
    scene = str(Path(root) / study["scene"])
    for where, args in distinct_scenes(study):
        for message in scene_errors(packsim, scene, args):
            where_by_message.setdefault(message, []).append(where)
    return [f"{message} (at {', '.join(wheres)})" for message, wheres in where_by_message.items()]
