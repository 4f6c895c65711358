# Over the runs of a study: per-run and per-size tables, Table II beside the paper's,
# and the Eq. 10 and Eq. 13 fits.
# Light rules: on a cluster they run on the submitting host.
localrules:
    aggregate_study,
    tabulate_table2,
    fit_eq10,
    fit_eq13,


rule aggregate_study:
    input:
        analyses=run_file("analysis"),
        packings=run_file("packing.h5"),
    output:
        runs=f"{RESULTS}/aggregate/runs.csv",
        by_size=f"{RESULTS}/aggregate/summary_by_size.csv",
        rdf=f"{RESULTS}/aggregate/rdf_by_size.csv",
        angles=f"{RESULTS}/aggregate/angles_by_size.csv",
        coordination=f"{RESULTS}/aggregate/coordination_by_size.csv",
        force_ratio_pdf=f"{RESULTS}/aggregate/force_ratio_pdf_by_size.csv",
        profile=f"{RESULTS}/aggregate/porosity_profile_by_size.csv",
        size_classes=f"{RESULTS}/aggregate/size_classes_by_size.csv",
        size_distribution=f"{RESULTS}/aggregate/size_distribution_by_size.csv",
        provenance=f"{RESULTS}/aggregate/provenance.yaml",
    log:
        f"{LOGS}/aggregate/aggregate_study.log",
    conda:
        "../envs/python.yaml"
    script:
        "../scripts/aggregate_study.py"


rule tabulate_table2:
    input:
        by_size=f"{RESULTS}/aggregate/summary_by_size.csv",
        paper="paper/reference/table2.csv",
    output:
        csv=f"{RESULTS}/tables/table2.csv",
        md=f"{RESULTS}/tables/table2.md",
    params:
        sweep=SWEEP_KEYS,
        scene_values=sweep_scene_values(),
    log:
        f"{LOGS}/tables/table2.log",
    conda:
        "../envs/python.yaml"
    script:
        "../scripts/tabulate_table2.py"


rule fit_eq10:
    input:
        runs=f"{RESULTS}/aggregate/runs.csv",
        paper="paper/reference/eq10.csv",
    output:
        f"{RESULTS}/fits/eq10.csv",
    params:
        separations=STUDY["analysis"]["critical_separations"],
        contact_separation=STUDY["analysis"]["contact_separation"],
    log:
        f"{LOGS}/fits/eq10.log",
    conda:
        "../envs/python.yaml"
    script:
        "../scripts/fit_eq10.py"


rule fit_eq13:
    input:
        runs=f"{RESULTS}/aggregate/runs.csv",
        paper="paper/reference/eq13.csv",
    output:
        f"{RESULTS}/fits/eq13.csv",
    params:
        statistic=STUDY["figures"]["force_ratio_statistic"],
    log:
        f"{LOGS}/fits/eq13.log",
    conda:
        "../envs/python.yaml"
    script:
        "../scripts/fit_eq13.py"


# The force-ratio study (figures.wanted has fig_force_ratio): do the routes at a fixed size
# fall on the size route's curve of porosity and N̄ against the force ratio?
localrules:
    force_ratio_collapse,


rule force_ratio_collapse:
    input:
        by_size=f"{RESULTS}/aggregate/summary_by_size.csv",
        paper="paper/reference/eq13.csv",
    output:
        csv=f"{RESULTS}/force_ratio/collapse.csv",
        md=f"{RESULTS}/force_ratio/collapse.md",
    params:
        scene_values=sweep_scene_values(),
        statistic=STUDY["figures"]["force_ratio_statistic"],
    log:
        f"{LOGS}/force_ratio/collapse.log",
    conda:
        "../envs/python.yaml"
    script:
        "../scripts/force_ratio_collapse.py"


# The size-distribution study (figures.wanted has fig_size_distribution): each width against
# the monosized packing, overall and per size class, and the sizes packed beside those asked.
localrules:
    size_distribution_report,


rule size_distribution_report:
    input:
        by_size=f"{RESULTS}/aggregate/summary_by_size.csv",
        size_classes=f"{RESULTS}/aggregate/size_classes_by_size.csv",
        size_distribution=f"{RESULTS}/aggregate/size_distribution_by_size.csv",
    output:
        md=f"{RESULTS}/size_distribution/size_distribution.md",
    log:
        f"{LOGS}/size_distribution/report.log",
    conda:
        "../envs/python.yaml"
    script:
        "../scripts/size_distribution_report.py"


# The finite-size study (figures.wanted has fig_finite_size): ε and N̄ at each N against the
# smallest N at the same size, by the width and the height route, with each run's wall time.
localrules:
    finite_size_report,


rule finite_size_report:
    input:
        runs=f"{RESULTS}/aggregate/runs.csv",
    output:
        csv=f"{RESULTS}/finite_size/finite_size.csv",
        md=f"{RESULTS}/finite_size/finite_size.md",
    params:
        scene=finite_size_scene(),
    log:
        f"{LOGS}/finite_size/report.log",
    conda:
        "../envs/python.yaml"
    script:
        "../scripts/finite_size_report.py"
