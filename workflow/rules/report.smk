# The report: paper/report.md.in filled with generated parts only (tables, fits, settings,
# figures, the check's statement). Written to paper/generated/<study>/ (not committed).
# The same figures, with the same captions, are marked for Snakemake's HTML report
# (`snakemake --report`), whose front page is ../report/workflow.rst.
report: "../report/workflow.rst"


# Light rules: on a cluster they run on the submitting host.
localrules:
    render_report,


rule render_report:
    input:
        unpack(report_sections),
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
