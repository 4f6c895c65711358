$schema: "http://json-schema.org/draft-07/schema#"
title: study
description: >
  One study of the fine-particle packing workflow: which packings to simulate, how to
  analyse them, which figures to draw and how to check them against the paper.
  Science only: threads, memory and cluster settings live in profiles/.
type: object
additionalProperties: false
required: [name, description, scene, grid, reference]

properties:
  name:
    type: string
    pattern: "^[A-Za-z0-9_-]+$"
    description: results go under results/<name>/
  description:
    type: string
    minLength: 1
  scene:
    type: string
    description: base scene YAML (relative to the repository root), e.g. scenes/paper.yaml

  grid:
    type: object
    additionalProperties: false
    required: [diameters_um, seeds]
    properties:
      diameters_um:
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: number, exclusiveMinimum: 0, maximum: 100000}
      seeds:
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: integer, minimum: 0}

  overrides:
    description: scene keys (dotted paths, as for packsim --set) applied to every run
    type: object
    default: {}
    propertyNames: {pattern: "^[A-Za-z_][A-Za-z0-9_]*(\\.[A-Za-z_][A-Za-z0-9_]*)+$"}
    not:
      anyOf:
        - required: [particles.diameter_m]
        - required: [run.seed]
        - required: [run.threads]

  overrides_by_size:
    description: extra scene keys for one particle size (applied after `overrides`)
    type: array
    default: []
    items:
      type: object
      additionalProperties: false
      required: [d_um, set]
      properties:
        d_um: {type: number, exclusiveMinimum: 0}
        set:
          type: object
          propertyNames: {pattern: "^[A-Za-z_][A-Za-z0-9_]*(\\.[A-Za-z_][A-Za-z0-9_]*)+$"}
          not:
            anyOf:
              - required: [particles.diameter_m]
              - required: [run.seed]
              - required: [run.threads]

  analysis:
    type: object
    additionalProperties: false
    default: {}
    properties:
      sample: {type: string, enum: [slab, sphere], default: slab}
      floor_margin_d: {type: number, minimum: 0, default: 2.0}
      surface_margin_d: {type: number, minimum: 0, default: 2.0}
      contact_separation: {type: number, minimum: 1.0, maximum: 2.0, default: 1.005}
      critical_separations:
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: number, minimum: 1.0, maximum: 2.0}
        default: [1.005]

  figures:
    type: object
    additionalProperties: false
    default: {}
    properties:
      wanted:
        type: array
        uniqueItems: true
        items:
          type: string
          enum: [fig02_snapshots, fig03_contact_network, fig04_porosity_vs_size, fig05_rdf,
                 fig06_angles, fig07_n_within, fig08_coordination,
                 fig09_coordination_vs_porosity, fig10_vdw_ratio_pdf, fig11_contact_ratio_pdf,
                 fig12_porosity_vs_force_ratio]
        default: [fig02_snapshots, fig03_contact_network, fig04_porosity_vs_size, fig05_rdf,
                  fig06_angles, fig07_n_within, fig08_coordination,
                  fig09_coordination_vs_porosity, fig10_vdw_ratio_pdf, fig11_contact_ratio_pdf,
                  fig12_porosity_vs_force_ratio]
      snapshots:
        description: which run Fig. 2 shows (its times come from output.snapshot_times_s)
        type: object
        additionalProperties: false
        properties:
          d_um: {type: number, exclusiveMinimum: 0}
          seed: {type: integer, minimum: 0}
      contact_network:
        description: sizes (and the seed) whose central-sphere networks Fig. 3 shows
        type: object
        additionalProperties: false
        properties:
          diameters_um:
            type: array
            items: {type: number, exclusiveMinimum: 0}
          seed: {type: integer, minimum: 0}
      force_ratio_statistic:
        description: per-packing force ratio on Fig. 12's axis and in the Eq. 13 fit (mean or geometric mean over the sample)
        type: string
        enum: [mean, geomean]
        default: mean

  reference:
    type: object
    additionalProperties: false
    required: [checks]
    properties:
      require_settled:
        description: the check fails for any run that did not end at rest (stop_reason)
        type: boolean
        default: true
      checks:
        type: array
        items:
          type: object
          additionalProperties: false
          required: [quantity, tolerance]
          properties:
            quantity: {type: string, enum: [porosity, coordination_mean]}
            against:
              description: >
                table2: the paper's Table II value at the same size;
                coarse_limits: porosity must lie between random dense and random loose packing
              type: string
              enum: [table2, coarse_limits]
              default: table2
            d_um:
              description: sizes to check (default every size of the grid that has a reference)
              type: array
              items: {type: number, exclusiveMinimum: 0}
            tolerance:
              type: object
              additionalProperties: false
              required: [abs, source]
              properties:
                abs:
                  description: absolute tolerance on |study mean - reference|
                  type: number
                  exclusiveMinimum: 0
                seed_spread_factor:
                  description: >
                    if given, the tolerance is max(abs, k * s * sqrt(1 + 1/n)), s the seed
                    standard deviation of the study (n seeds) and the paper's single packing
                    taken to scatter as much as one of ours
                  type: number
                  exclusiveMinimum: 0
                source:
                  description: where the number comes from (measured spread, stated uncertainty)
                  type: string
                  minLength: 10
