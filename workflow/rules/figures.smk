# The paper's figures: one table (name -> what its script reads, and its plot settings) and
# one rule that draws any of them with figures/<name>.py, PNG and PDF each. A new figure is a
# script and a row here (and its name in the schema's figures.wanted). Plot styling only in
# `settings` (offsets, ranges); every number drawn comes from the data. The rule's input and
# params functions are in common.smk (figure_input, figure_settings, figure_caption).
AGGREGATE = f"{RESULTS}/aggregate"

FIGURES = {
    "fig02_snapshots": {"input": {"packing": snapshot_packing()}},
    "fig03_contact_network": {
        "input": {"analyses": network_analyses(), "packings": network_packings()}},
    "fig04_porosity_vs_size": {
        "input": {"by_size": f"{AGGREGATE}/summary_by_size.csv",
                  "paper": "paper/reference/table2.csv"}},
    "fig05_rdf": {
        "input": {"rdf": f"{AGGREGATE}/rdf_by_size.csv"},
        "settings": {"offset": 1.5, "g_max": 4.0}},
    "fig06_angles": {"input": {"angles": f"{AGGREGATE}/angles_by_size.csv"}},
    "fig07_n_within": {
        "input": {"rdf": f"{AGGREGATE}/rdf_by_size.csv"},
        "settings": {"r_max": 2.5}},
    "fig08_coordination": {
        "input": {"coordination": f"{AGGREGATE}/coordination_by_size.csv"},
        "settings": {"contact_separation": STUDY["analysis"]["contact_separation"]}},
    "fig09_coordination_vs_porosity": {
        "input": {"by_size": f"{AGGREGATE}/summary_by_size.csv",
                  "fits": f"{RESULTS}/fits/eq10.csv", "paper": "paper/reference/eq10.csv",
                  "table2": "paper/reference/table2.csv"}},
    "fig10_vdw_ratio_pdf": {"input": {"pdf": f"{AGGREGATE}/force_ratio_pdf_by_size.csv"}},
    "fig11_contact_ratio_pdf": {"input": {"pdf": f"{AGGREGATE}/force_ratio_pdf_by_size.csv"}},
    "fig12_porosity_vs_force_ratio": {
        "input": {"by_size": f"{AGGREGATE}/summary_by_size.csv",
                  "fits": f"{RESULTS}/fits/eq13.csv", "paper": "paper/reference/eq13.csv"},
        "settings": {"statistic": STUDY["figures"]["force_ratio_statistic"]}},
    # The studies of swept scene keys: their tables hold one column a swept key.
    "fig_force_ratio": {
        "input": {"table": f"{AGGREGATE}/summary_by_size.csv", "scene": STUDY["scene"],
                  "paper": "paper/reference/eq13.csv"},
        "settings": {"statistic": STUDY["figures"]["force_ratio_statistic"],
                     "overrides": STUDY["overrides"]}},
    "fig_size_distribution": {"input": {"table": f"{AGGREGATE}/summary_by_size.csv"}},
    "fig_finite_size": {"input": {"table": f"{RESULTS}/finite_size/finite_size.csv"}},
}


# Light rule: on a cluster it runs on the submitting host.
localrules:
    plot_figure,


rule plot_figure:
    input:
        unpack(figure_input),
    output:
        png=report(f"{RESULTS}/figures/{{figure}}.png", caption="../report/figure.rst",
                   category="Figures"),
        pdf=f"{RESULTS}/figures/{{figure}}.pdf",
    params:
        settings=figure_settings,
        caption=figure_caption,  # read by ../report/figure.rst
    log:
        f"{LOGS}/figures/{{figure}}.log",
    wildcard_constraints:
        figure="|".join(FIGURES),
    conda:
        "../envs/python.yaml"
    script:
        "../../figures/draw.py"
