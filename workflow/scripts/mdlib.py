"""Small Markdown helpers for generated report parts (numbers always come from data)."""
import math


def fmt(value, digits=3, std=None):
    """A number for a table: '—' when missing, 'mean ± std' when a spread is given. A mean
    with a spread keeps its trailing zeros (0.780 ± 0.006: three significant digits stated,
    three shown); a plain number drops them."""
    if value is None or (isinstance(value, float) and not math.isfinite(value)):
        return "—"
    if isinstance(value, str):
        return value
    value = float(value)
    spread = std is not None and isinstance(std, float) and math.isfinite(std)
    if value.is_integer() and abs(value) < 1e7:
        text = str(int(value))
    else:
        text = f"{value:{'#' if spread else ''}.{digits}g}"
    if spread:
        text += f" ± {std:.1g}"
    return text


def few_seeds_note(seeds):
    """A caution for standard errors from two seeds (seeds: the seed counts of a table's
    points); '' where every point has three or more (or one: no std, no z at all)."""
    if 2 not in set(seeds):
        return ""
    return (" With two seeds at some points a seed std rests on one degree of freedom: it can "
            "come out far too small or too large, so one z of a few is weak evidence either way; "
            "a pattern over many points is not.")


def table(header, rows):
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(str(c) for c in row) + " |" for row in rows]
    return "\n".join(lines) + "\n"


def write_atomically(path, text):
    """Write `text` to path via path.tmp and a rename: a reader never sees half a file."""
    from pathlib import Path
    path = Path(path)
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text(text)
    tmp.replace(path)
