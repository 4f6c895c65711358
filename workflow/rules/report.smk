# The report: paper/report.md.in filled with generated parts only (tables, fits, settings,
# figures, the check's statement). Written to paper/generated/<study>/ (not committed).
# The same figures, with the same captions, are marked for Snakemake's HTML report
# (`snakemake --report`), whose front page is ../report/workflow.rst.
report: "../report/workflow.rst"


# The sections of the studies of swept keys, each with its figure (shown there, not again under
# Figures): the force-ratio finding where figures.wanted has fig_force_ratio; the size
# distribution's where it has fig_size_distribution.
STUDY_SECTIONS = {
    "fig_force_ratio": {"force_ratio_md": f"{RESULTS}/force_ratio/collapse.md",
                        "force_ratio_png": f"{RESULTS}/figures/fig_force_ratio.png"},
    "fig_size_distribution": {"size_distribution_md": f"{RESULTS}/size_distribution/size_distribution.md",
                              "size_distribution_png": f"{RESULTS}/figures/fig_size_distribution.png"},
}


def report_inputs(wildcards):
    """The optional sections' inputs by name (report_sections' and STUDY_SECTIONS')."""
    parts = report_sections(wildcards)
    for figure in wanted_figures():
        parts.update(STUDY_SECTIONS.get(figure, {}))
    return parts


# Light rules: on a cluster they run on the submitting host.
localrules:
    render_report,


rule render_report:
    input:
        unpack(report_inputs),
        template="paper/report.md.in",
        study=config["study"],
        table2=f"{RESULTS}/tables/table2.md",
        check_csv=f"{RESULTS}/check/check.csv",
        check_md=f"{RESULTS}/check/check.md",
        eq10=f"{RESULTS}/fits/eq10.csv",
        eq13=f"{RESULTS}/fits/eq13.csv",
        runs=f"{RESULTS}/aggregate/runs.csv",
        provenance=f"{RESULTS}/aggregate/provenance.yaml",
        figures=report_figures(),
        captions=[figure_caption_file(name) for name in wanted_figures()],
    output:
        report=report(f"{REPORT_DIR}/report.md", caption="../report/report_md.rst",
                      category="Report"),
        figures=directory(f"{REPORT_DIR}/figures"),
    params:
        study_name=STUDY["name"],
        description=STUDY["description"],
    log:
        f"{LOGS}/report/render_report.log",
    conda:
        "../envs/python.yaml"
    script:
        "../scripts/render_report.py"
