# One rule and one script (figures/<name>.py) per figure of the paper; PNG and PDF each.
# Plot styling only in params (offsets, ranges); every number drawn comes from the data.
# Light rules: on a cluster they run on the submitting host.
localrules:
    plot_fig02_snapshots,
    plot_fig03_contact_network,
    plot_fig04_porosity_vs_size,
    plot_fig05_rdf,
    plot_fig06_angles,
    plot_fig07_n_within,
    plot_fig08_coordination,
    plot_fig09_coordination_vs_porosity,
    plot_fig10_vdw_ratio_pdf,
    plot_fig11_contact_ratio_pdf,
    plot_fig12_porosity_vs_force_ratio,


rule plot_fig02_snapshots:
    input:
        packing=snapshot_packing(),
    output:
        png=f"{RESULTS}/figures/fig02_snapshots.png",
        pdf=f"{RESULTS}/figures/fig02_snapshots.pdf",
    log:
        f"{LOGS}/figures/fig02_snapshots.log",
    conda:
        "../envs/python.yaml"
    script:
        "../../figures/fig02_snapshots.py"


rule plot_fig03_contact_network:
    input:
        analyses=network_analyses(),
    output:
        png=f"{RESULTS}/figures/fig03_contact_network.png",
        pdf=f"{RESULTS}/figures/fig03_contact_network.pdf",
    log:
        f"{LOGS}/figures/fig03_contact_network.log",
    conda:
        "../envs/python.yaml"
    script:
        "../../figures/fig03_contact_network.py"


rule plot_fig04_porosity_vs_size:
    input:
        by_size=f"{RESULTS}/aggregate/summary_by_size.csv",
        paper="paper/reference/table2.csv",
    output:
        png=f"{RESULTS}/figures/fig04_porosity_vs_size.png",
        pdf=f"{RESULTS}/figures/fig04_porosity_vs_size.pdf",
    log:
        f"{LOGS}/figures/fig04_porosity_vs_size.log",
    conda:
        "../envs/python.yaml"
    script:
        "../../figures/fig04_porosity_vs_size.py"


rule plot_fig05_rdf:
    input:
        rdf=f"{RESULTS}/aggregate/rdf_by_size.csv",
    output:
        png=f"{RESULTS}/figures/fig05_rdf.png",
        pdf=f"{RESULTS}/figures/fig05_rdf.pdf",
    params:
        offset=1.5,
        g_max=4.0,
    log:
        f"{LOGS}/figures/fig05_rdf.log",
    conda:
        "../envs/python.yaml"
    script:
        "../../figures/fig05_rdf.py"


rule plot_fig06_angles:
    input:
        angles=f"{RESULTS}/aggregate/angles_by_size.csv",
    output:
        png=f"{RESULTS}/figures/fig06_angles.png",
        pdf=f"{RESULTS}/figures/fig06_angles.pdf",
    log:
        f"{LOGS}/figures/fig06_angles.log",
    conda:
        "../envs/python.yaml"
    script:
        "../../figures/fig06_angles.py"


rule plot_fig07_n_within:
    input:
        rdf=f"{RESULTS}/aggregate/rdf_by_size.csv",
    output:
        png=f"{RESULTS}/figures/fig07_n_within.png",
        pdf=f"{RESULTS}/figures/fig07_n_within.pdf",
    params:
        r_max=2.5,
    log:
        f"{LOGS}/figures/fig07_n_within.log",
    conda:
        "../envs/python.yaml"
    script:
        "../../figures/fig07_n_within.py"


rule plot_fig08_coordination:
    input:
        coordination=f"{RESULTS}/aggregate/coordination_by_size.csv",
    output:
        png=f"{RESULTS}/figures/fig08_coordination.png",
        pdf=f"{RESULTS}/figures/fig08_coordination.pdf",
    params:
        contact_separation=STUDY["analysis"]["contact_separation"],
    log:
        f"{LOGS}/figures/fig08_coordination.log",
    conda:
        "../envs/python.yaml"
    script:
        "../../figures/fig08_coordination.py"


rule plot_fig09_coordination_vs_porosity:
    input:
        by_size=f"{RESULTS}/aggregate/summary_by_size.csv",
        fits=f"{RESULTS}/fits/eq10.csv",
        paper="paper/reference/eq10.csv",
    output:
        png=f"{RESULTS}/figures/fig09_coordination_vs_porosity.png",
        pdf=f"{RESULTS}/figures/fig09_coordination_vs_porosity.pdf",
    log:
        f"{LOGS}/figures/fig09_coordination_vs_porosity.log",
    conda:
        "../envs/python.yaml"
    script:
        "../../figures/fig09_coordination_vs_porosity.py"


rule plot_fig10_vdw_ratio_pdf:
    input:
        pdf=f"{RESULTS}/aggregate/force_ratio_pdf_by_size.csv",
    output:
        png=f"{RESULTS}/figures/fig10_vdw_ratio_pdf.png",
        pdf=f"{RESULTS}/figures/fig10_vdw_ratio_pdf.pdf",
    log:
        f"{LOGS}/figures/fig10_vdw_ratio_pdf.log",
    conda:
        "../envs/python.yaml"
    script:
        "../../figures/fig10_vdw_ratio_pdf.py"


rule plot_fig11_contact_ratio_pdf:
    input:
        pdf=f"{RESULTS}/aggregate/force_ratio_pdf_by_size.csv",
    output:
        png=f"{RESULTS}/figures/fig11_contact_ratio_pdf.png",
        pdf=f"{RESULTS}/figures/fig11_contact_ratio_pdf.pdf",
    log:
        f"{LOGS}/figures/fig11_contact_ratio_pdf.log",
    conda:
        "../envs/python.yaml"
    script:
        "../../figures/fig11_contact_ratio_pdf.py"


rule plot_fig12_porosity_vs_force_ratio:
    input:
        by_size=f"{RESULTS}/aggregate/summary_by_size.csv",
        fits=f"{RESULTS}/fits/eq13.csv",
        paper="paper/reference/eq13.csv",
    output:
        png=f"{RESULTS}/figures/fig12_porosity_vs_force_ratio.png",
        pdf=f"{RESULTS}/figures/fig12_porosity_vs_force_ratio.pdf",
    params:
        statistic=STUDY["figures"]["force_ratio_statistic"],
    log:
        f"{LOGS}/figures/fig12_porosity_vs_force_ratio.log",
    conda:
        "../envs/python.yaml"
    script:
        "../../figures/fig12_porosity_vs_force_ratio.py"
