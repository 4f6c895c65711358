"""runpaths builds the run folder as Snakemake's Paramspace spells it, and reads it back."""
import pandas as pd
import pytest
from snakemake.utils import Paramspace

import runpaths


@pytest.mark.parametrize("d_um, seed, variant", [(1000, 1, None), (2.5, 3, None), (1, 12, "sf_0.2"),
                                                 (100.0, 2, "explicit")])
def test_run_subdir_is_the_paramspace_spelling_and_reads_back(d_um, seed, variant):
    columns = ["d_um", "seed"] if variant is None else ["variant", "d_um", "seed"]
    row = [runpaths.format_size(d_um), str(seed)] if variant is None else [variant, runpaths.format_size(d_um), str(seed)]
    space = Paramspace(pd.DataFrame([row], columns=columns))
    built = runpaths.run_subdir(d_um, seed, variant)
    assert built == space.instance_patterns.__next__()
    assert runpaths.parse_run(f"results/s/runs/{built}/analysis/summary.csv") == (variant, float(d_um), seed)


def test_a_path_without_a_run_is_refused():
    with pytest.raises(ValueError, match="no d_um~<size>/seed~<seed>"):
        runpaths.parse_run("results/s/runs/other/analysis")
    with pytest.raises(ValueError):
        runpaths.parse_run("results/s/runs/d_um~5/seed~1x/analysis")


def test_no_other_module_parses_run_paths(root):
    """Run folders are read back by runpaths alone: no script of the workflow, the figures or
    the benchmarks takes `d_um~`, `seed~` or `variant~` apart by itself."""
    import re
    parsing = re.compile(r"""(removeprefix\(\s*["'](d_um|seed|variant)~|re\.compile\([^)]*(d_um|seed|variant)~)""")
    offenders = []
    for folder in ("workflow/scripts", "figures", "bench"):
        for path in sorted((root / folder).glob("*.py")):
            if path.name != "runpaths.py" and parsing.search(path.read_text()):
                offenders.append(str(path.relative_to(root)))
    assert offenders == []
