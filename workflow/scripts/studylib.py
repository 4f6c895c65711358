"""Reading, validating and expanding a study YAML (used by workflow/rules/common.smk and tests).

A study is checked against workflow/schemas/study.schema.yaml and then for consistency
(sizes named in overrides, figures and checks must be in the grid). Every problem is reported
as `<key path>: <message>`, all at once, before any job is scheduled.
"""
import itertools
import math
from pathlib import Path

import jsonschema
import yaml

from runpaths import VALUE_SPELLING, format_size, format_value, run_subdir  # noqa: F401  (re-exported for the rules)


class StudyError(Exception):
    """A study file that cannot be run; the message names the offending keys."""


def _key_path(error):
    parts = [str(p) for p in error.absolute_path]
    return ".".join(parts) if parts else "(top level)"


def _fill_defaults(instance, schema):
    """Insert the schema's `default`s into `instance`, recursing into objects and arrays."""
    if not isinstance(instance, dict):
        return
    for key, sub in schema.get("properties", {}).items():
        if key not in instance and "default" in sub:
            instance[key] = yaml.safe_load(yaml.safe_dump(sub["default"]))
        if key in instance:
            if sub.get("type") == "object":
                _fill_defaults(instance[key], sub)
            elif sub.get("type") == "array" and isinstance(instance[key], list):
                for item in instance[key]:
                    _fill_defaults(item, sub.get("items", {}))


def _inner_errors(errors):
    """A `oneOf` error (grid.sweep: a block or a list of blocks) as the errors inside the
    alternative of the instance's own type: what is wrong, not that nothing matched."""
    for error in errors:
        context = list(error.context or [])
        wrong_type = {e.schema_path[0] for e in context if e.validator == "type" and not e.relative_path}
        inner = [e for e in context if e.schema_path[0] not in wrong_type]
        if error.validator == "oneOf" and inner:
            yield from _inner_errors(inner)
        else:
            yield error


def schema_errors(study, schema):
    """Messages `key.path: problem` for every schema violation (empty if valid)."""
    validator = jsonschema.Draft7Validator(schema)
    messages = []
    for error in sorted(_inner_errors(validator.iter_errors(study)), key=lambda e: list(map(str, e.absolute_path))):
        where = _key_path(error)
        if error.validator == "not":
            what = "must not set particles.diameter_m, run.seed or run.threads (the grid and the profile own them)"
        elif error.validator == "additionalProperties" and "does not match any of the regexes" in error.message:
            what = (error.message.split(" does not match")[0] + ": unknown key (a scene key is dotted, "
                    "e.g. material.hamaker_j)")
        elif error.validator == "additionalProperties":
            what = error.message.replace("Additional properties are not allowed", "unknown key")
        else:
            what = error.message
        messages.append(f"{where}: {what}")
    return messages


def _same_size(a, b):
    return math.isclose(float(a), float(b), rel_tol=1e-9)


def seeds_for(study, d_um):
    """The seeds of one size: its grid.seeds_by_size entry, else grid.seeds."""
    for entry in study["grid"].get("seeds_by_size", []):
        if _same_size(entry["d_um"], d_um):
            return list(entry["seeds"])
    return list(study["grid"]["seeds"])


def _seed_errors(study, in_grid):
    """grid.seeds_by_size names sizes of the grid, once each; the figures' seeds are run."""
    messages = []
    seen = []
    for i, entry in enumerate(study["grid"].get("seeds_by_size", [])):
        if not in_grid(entry["d_um"]):
            messages.append(f"grid.seeds_by_size.{i}.d_um: {entry['d_um']} is not in grid.diameters_um")
        if any(_same_size(entry["d_um"], d) for d in seen):
            messages.append(f"grid.seeds_by_size.{i}.d_um: {entry['d_um']} is given twice")
        seen.append(entry["d_um"])
    figs = study.get("figures", {})
    snap = figs.get("snapshots", {})
    if "seed" in snap:
        sizes = [snap["d_um"]] if "d_um" in snap else study["grid"]["diameters_um"]
        if not any(snap["seed"] in seeds_for(study, d) for d in sizes):
            messages.append(f"figures.snapshots.seed: {snap['seed']} is not a seed of the size shown")
    net = figs.get("contact_network", {})
    if "seed" in net:
        for d in net.get("diameters_um", study["grid"]["diameters_um"]):
            if in_grid(d) and net["seed"] not in seeds_for(study, d):
                messages.append(f"figures.contact_network.seed: {net['seed']} is not a seed of {d} µm")
    return messages


def consistency_errors(study, root="."):
    """Cross-key problems the schema cannot express."""
    messages = []
    sizes = study["grid"]["diameters_um"]

    def in_grid(d):
        return any(_same_size(d, s) for s in sizes)

    if not (Path(root) / study["scene"]).is_file():
        messages.append(f"scene: file {study['scene']} not found")
    messages += _seed_errors(study, in_grid)
    for i, entry in enumerate(study.get("overrides_by_size", [])):
        if not in_grid(entry["d_um"]):
            messages.append(f"overrides_by_size.{i}.d_um: {entry['d_um']} is not in grid.diameters_um")
    figs = study.get("figures", {})
    snap = figs.get("snapshots", {})
    if "d_um" in snap and not in_grid(snap["d_um"]):
        messages.append(f"figures.snapshots.d_um: {snap['d_um']} is not in grid.diameters_um")
    net = figs.get("contact_network", {})
    for i, d in enumerate(net.get("diameters_um", [])):
        if not in_grid(d):
            messages.append(f"figures.contact_network.diameters_um.{i}: {d} is not in grid.diameters_um")
    analysis = study.get("analysis", {})
    if "contact_separation" in analysis and "critical_separations" in analysis:
        if not any(math.isclose(analysis["contact_separation"], c) for c in analysis["critical_separations"]):
            messages.append("analysis.critical_separations: must include analysis.contact_separation")
    for i, check in enumerate(study["reference"]["checks"]):
        for j, d in enumerate(check.get("d_um", [])):
            if not in_grid(d):
                messages.append(f"reference.checks.{i}.d_um.{j}: {d} is not in grid.diameters_um")
        if check.get("against") == "coarse_limits" and check["quantity"] != "porosity":
            messages.append(f"reference.checks.{i}.against: coarse_limits applies to porosity only")
    messages += _variant_errors(study, in_grid)
    messages += _sweep_errors(study, in_grid)
    return messages


def sweep_blocks(study):
    """grid.sweep as a list of blocks (a single block may be given as a mapping); [] if none."""
    sweep = study["grid"].get("sweep") or []
    return [sweep] if isinstance(sweep, dict) else list(sweep)


# A sweep block's own options beside its scene keys: where and with which seeds it runs.
BLOCK_OPTIONS = ("diameters_um", "seeds")


def sweep_keys(study):
    """The scene keys the study sweeps, in the order of its first block."""
    blocks = sweep_blocks(study)
    return [k for k in blocks[0] if k not in BLOCK_OPTIONS] if blocks else []


def has_sweep(study):
    return bool(sweep_keys(study))


def _sweep_errors(study, in_grid):
    """Every block names the same keys, at sizes of the grid, with values a path can spell and
    seeds each of its sizes has; a swept key is not also an override (its values come from the
    sweep alone)."""
    messages = []
    blocks = sweep_blocks(study)
    if blocks and has_variants(study):
        messages.append("grid.sweep: a study with variants cannot also sweep scene keys")
    keys = sweep_keys(study)
    if blocks and not keys:
        messages.append("grid.sweep.0: names no scene key to sweep")
    many = isinstance(study["grid"].get("sweep"), list)
    for i, block in enumerate(blocks):
        where = f"grid.sweep.{i}" if many else "grid.sweep"
        have = [k for k in block if k not in BLOCK_OPTIONS]
        for k in keys:
            if k not in have:
                messages.append(f"{where}: lacks {k} (every block names the same swept keys)")
        for k in have:
            if k not in keys:
                messages.append(f"{where}.{k}: not swept by the first block (every block names the same keys)")
        for j, d in enumerate(block.get("diameters_um", [])):
            if not in_grid(d):
                messages.append(f"{where}.diameters_um.{j}: {d} is not in grid.diameters_um")
        sizes = [d for d in block.get("diameters_um") or study["grid"]["diameters_um"] if in_grid(d)]
        for j, seed in enumerate(block.get("seeds", [])):
            lacking = [format_size(d) for d in sizes if seed not in seeds_for(study, d)]
            if lacking:
                messages.append(f"{where}.seeds.{j}: {seed} is not a seed of {', '.join(lacking)} µm "
                                "(a block runs a subset of its sizes' grid.seeds or grid.seeds_by_size)")
        for k in have:
            spelt = [format_value(v) for v in block[k]]
            for j, (v, text) in enumerate(zip(block[k], spelt)):
                if not VALUE_SPELLING.match(text):
                    messages.append(f"{where}.{k}.{j}: {v!r} cannot be spelt in a run path "
                                    "(letters, digits and _ . + - only)")
                elif text in spelt[:j]:
                    messages.append(f"{where}.{k}.{j}: {v!r} is given twice")
    for k in keys:
        if k in study.get("overrides", {}):
            messages.append(f"overrides.{k}: also swept by grid.sweep (a swept key takes its values from the sweep only)")
        for i, entry in enumerate(study.get("overrides_by_size", [])):
            if k in entry["set"]:
                messages.append(f"overrides_by_size.{i}.set.{k}: also swept by grid.sweep")
    return messages


def _variant_errors(study, in_grid):
    """Variants: unique names, sizes in the grid, the reference and baseline named."""
    messages = []
    variants = study.get("variants", [])
    names = [v["name"] for v in variants]
    for i, name in enumerate(names):
        if name in names[:i]:
            messages.append(f"variants.{i}.name: {name} is used twice")
    for i, v in enumerate(variants):
        for j, d in enumerate(v.get("diameters_um", [])):
            if not in_grid(d):
                messages.append(f"variants.{i}.diameters_um.{j}: {d} is not in grid.diameters_um")
        for j, seed in enumerate(v.get("seeds", [])):
            if seed not in study["grid"]["seeds"]:
                messages.append(f"variants.{i}.seeds.{j}: {seed} is not in grid.seeds")
    tradeoff = study.get("tradeoff", {})
    for key in ("reference", "baseline"):
        if key in tradeoff and tradeoff[key] not in names:
            messages.append(f"tradeoff.{key}: {tradeoff[key]} is not the name of a variant")
    lo, hi = tradeoff.get("rdf_range_d", [0.0, 1.0])
    if not lo < hi:
        messages.append("tradeoff.rdf_range_d: the lower end must be below the upper end")
    if "reference" in tradeoff and tradeoff["reference"] in names:
        # Table II, the figures and the check use the reference variant's runs.
        ref_sizes = variant_sizes(study, tradeoff["reference"])
        figs = study.get("figures", {})
        snap = figs.get("snapshots", {})
        if "d_um" in snap and not any(_same_size(snap["d_um"], d) for d in ref_sizes):
            messages.append(f"figures.snapshots.d_um: {snap['d_um']} is not a size of the reference variant")
        for i, d in enumerate(figs.get("contact_network", {}).get("diameters_um", [])):
            if not any(_same_size(d, r) for r in ref_sizes):
                messages.append(f"figures.contact_network.diameters_um.{i}: {d} is not a size of the reference variant")
    return messages


def load_study(path, schema_path, root="."):
    """Read, validate and default-fill a study; raise StudyError naming every bad key."""
    path = Path(path)
    if not path.is_file():
        raise StudyError(f"study file {path} not found")
    try:
        study = yaml.safe_load(path.read_text())
    except yaml.YAMLError as err:
        raise StudyError(f"study {path}: not valid YAML: {err}") from None
    if not isinstance(study, dict):
        raise StudyError(f"study {path}: expected a mapping at the top level")
    schema = yaml.safe_load(Path(schema_path).read_text())
    messages = schema_errors(study, schema)
    if not messages:
        _fill_defaults(study, schema)
        messages = consistency_errors(study, root)
    if messages:
        raise StudyError(f"study {path} is not valid:\n  " + "\n  ".join(messages))
    return study


def yaml_value(value):
    """A Python value as the one-line YAML text packsim --set parses."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return repr(value)
    if isinstance(value, (int, str)) and not isinstance(value, bool):
        return str(value)
    return yaml.safe_dump(value, default_flow_style=True).strip()


def has_variants(study):
    return bool(study.get("variants"))


def variant(study, name):
    """The variant called `name` (KeyError if there is none)."""
    for v in study.get("variants", []):
        if v["name"] == name:
            return v
    raise KeyError(f"no variant {name!r} in study {study.get('name')}")


def variant_sizes(study, name):
    """Sizes (as in grid.diameters_um, grid order) at which a variant runs."""
    wanted = variant(study, name).get("diameters_um")
    sizes = study["grid"]["diameters_um"]
    if not wanted:
        return list(sizes)
    return [d for d in sizes if any(_same_size(d, w) for w in wanted)]


def reference_variant(study):
    """The variant Table II, the figures and the check use; None for a study without variants."""
    return study["tradeoff"]["reference"] if has_variants(study) else None


def sweep_points(study, d_um):
    """The swept values at one size: tuples of (key, value) in sweep_keys order, each point
    once (blocks sharing a point, e.g. routes through the scene's values, run it once);
    [()] for a study that sweeps nothing."""
    keys = sweep_keys(study)
    if not keys:
        return [()]
    points = []
    for block in sweep_blocks(study):
        sizes = block.get("diameters_um") or study["grid"]["diameters_um"]
        if not any(_same_size(d_um, d) for d in sizes):
            continue
        for values in itertools.product(*(block[k] for k in keys)):
            point = tuple(zip(keys, values))
            if all(_spelt(point) != _spelt(p) for p in points):
                points.append(point)
    return points


def _spelt(point):
    return tuple((k, format_value(v)) for k, v in point)


def point_seeds(study, d_um, point=()):
    """The seeds of one sweep point at one size: those of every block that has the point
    there (a block's `seeds`, a subset of the size's; default all of the size's), in the
    size's seed order. Without grid.sweep, the size's seeds."""
    seeds = seeds_for(study, d_um)
    if not point:
        return seeds
    wanted = set()
    for block in sweep_blocks(study):
        sizes = block.get("diameters_um") or study["grid"]["diameters_um"]
        if any(_same_size(d_um, d) for d in sizes) and all(
                any(format_value(v) == format_value(b) for b in block[k]) for k, v in point):
            wanted.update(block.get("seeds") or seeds)
    return [s for s in seeds if s in wanted]


def runs(study):
    """Every run as (variant, sweep point, d_um, seed): wildcard strings for size and seed,
    the point as (key, value) pairs (() without grid.sweep). Sizes in grid order, then the
    points, then the seeds (each point its blocks' seeds, point_seeds)."""
    if has_variants(study):
        return [(v, (), d, s) for v, d, s in run_grid(study)]
    return [(None, point, format_size(d), str(s)) for d in study["grid"]["diameters_um"]
            for point in sweep_points(study, d) for s in point_seeds(study, d, point)]


def sweep_value(study, key, spelling):
    """The study's value of a swept key from its path spelling (KeyError if none)."""
    for block in sweep_blocks(study):
        for v in block.get(key, []):
            if format_value(v) == spelling:
                return v
    raise KeyError(f"{key}~{spelling} is not a value of grid.sweep")


def same_value(a, b):
    """Two scene values alike as packsim reads them (PyYAML reads 1.0e7 as text)."""
    from runpaths import read_value
    return a is not None and b is not None and \
        format_value(read_value(format_value(a))) == format_value(read_value(format_value(b)))


def scene_value(study, key, d_um, root="."):
    """What a swept key would be at a size without the sweep: the study's scene file (with
    its overrides); None when the scene file does not name it (then packsim's default)."""
    scene = Path(root) / study["scene"]
    node = yaml.safe_load(scene.read_text()) if scene.is_file() else {}
    for part in key.split("."):
        node = node.get(part) if isinstance(node, dict) else None
    settings = scene_settings(study, d_um)
    return settings.get(key, node)


def run_grid(study):
    """Rows (variant, d_um, seed) of every run, as wildcard strings (each size its own seeds,
    grid.seeds_by_size); without variants the variant is None and the run folders are d_um~<d>/seed~<s> exactly as before variants."""
    def seeds(d):
        return [str(s) for s in seeds_for(study, d)]
    if not has_variants(study):
        return [(None, format_size(d), s) for d in study["grid"]["diameters_um"] for s in seeds(d)]
    return [(v["name"], format_size(d), s) for v in study["variants"]
            for d in variant_sizes(study, v["name"]) for s in seeds(d)
            if int(s) in variant_seeds(study, v["name"])]


def variant_seeds(study, name):
    """Seeds a variant runs (its `seeds`, a subset of grid.seeds; default all of them): a
    one-factor screen runs one seed a variant against a reference with several."""
    return list(variant(study, name).get("seeds") or study["grid"]["seeds"])


def scene_settings(study, d_um, variant_name=None):
    """Ordered {key.path: value} for one run: the study's overrides, then its size-specific
    ones, then the variant's `set` (the variant is what is being measured, so it wins)."""
    settings = dict(study.get("overrides", {}))
    for entry in study.get("overrides_by_size", []):
        if _same_size(entry["d_um"], d_um):
            settings.update(entry["set"])
    if variant_name is not None:
        settings.update(variant(study, variant_name)["set"])
    return settings


def set_arguments(study, d_um, seed, variant_name=None, sweep=()):
    """The packsim --set key=value strings for one run (diameter and seed first, the swept
    values last)."""
    args = [f"particles.diameter_m={float(d_um) * 1e-6:.6e}", f"run.seed={int(seed)}"]
    args += [f"{k}={yaml_value(v)}" for k, v in scene_settings(study, d_um, variant_name).items()]
    args += [f"{k}={yaml_value(v)}" for k, v in sweep]
    return args


def analysis_arguments(study):
    """The packstat options for every run of a study."""
    a = study["analysis"]
    seps = ",".join(f"{c:g}" for c in a["critical_separations"])
    return [
        "--sample", a["sample"],
        "--floor-margin-d", f"{a['floor_margin_d']:g}",
        "--surface-margin-d", f"{a['surface_margin_d']:g}",
        "--critical-separations", seps,
        "--contact-separation", f"{a['contact_separation']:g}",
    ]
