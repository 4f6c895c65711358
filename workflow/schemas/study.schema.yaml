$schema: "http://json-schema.org/draft-07/schema#"
title: study
description: >
  One study of the fine-particle packing workflow: which packings to simulate, how to
  analyse them, which figures to draw and how to check them against the paper.
  Science only: threads, memory and cluster settings live in profiles/.
type: object
additionalProperties: false
required: [name, description, scene, grid, reference]
dependencies:
  variants: [tradeoff]
  tradeoff: [variants]

definitions:
  sweep_block:
    type: object
    minProperties: 1
    additionalProperties: false
    properties:
      diameters_um:
        description: the sizes this block sweeps at (default every size of grid.diameters_um)
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: number, exclusiveMinimum: 0}
      seeds:
        description: >
          the seeds this block runs (a subset of each of its sizes' seeds, grid.seeds or
          grid.seeds_by_size; default all of them): fewer seeds at a dear point, e.g. a large
          N; a point in several blocks runs the union of their seeds
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: integer, minimum: 0}
    patternProperties:
      "^[A-Za-z_][A-Za-z0-9_]*(\\.[A-Za-z_][A-Za-z0-9_]*)+$":
        description: the values of one scene key
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: [number, string, boolean]}
    not:
      anyOf:
        - required: [particles.diameter_m]
        - required: [run.seed]
        - required: [run.threads]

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
        description: the seeds of every size (unless seeds_by_size gives a size its own)
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: integer, minimum: 0}
      sweep:
        description: >
          scene keys (dotted, as for packsim --set) swept beside the sizes and seeds: one
          block {key: [values], ...} is a full factorial of its keys' values with the sizes
          (its own `diameters_um`, default grid.diameters_um) and each size's seeds; a list
          of blocks is the union of their factorials (each naming the same keys), e.g. one
          route per key through a shared point. Each combination is checked by packsim check
          before anything is scheduled. Runs go to runs/<key>~<value>/.../d_um~<d>/seed~<s>/.
        oneOf:
          - $ref: "#/definitions/sweep_block"
          - type: array
            minItems: 1
            items: {$ref: "#/definitions/sweep_block"}
      seeds_by_size:
        description: >
          seeds for some sizes instead of `seeds`, e.g. fewer seeds at an expensive size:
          [{d_um: 1, seeds: [1]}, {d_um: 1000, seeds: [1, 2, 3, 4]}]
        type: array
        default: []
        items:
          type: object
          additionalProperties: false
          required: [d_um, seeds]
          properties:
            d_um: {type: number, exclusiveMinimum: 0}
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

  variants:
    description: >
      Named settings compared with each other (the speed/accuracy trade-off study). Each
      variant's `set` is applied after `overrides` and `overrides_by_size`; its runs go under
      results/<name>/runs/variant~<variant>/d_um~<d>/seed~<s>/. Without `variants` a study
      has one unnamed variant and its runs stay at runs/d_um~<d>/seed~<s>/.
    type: array
    minItems: 1
    items:
      type: object
      additionalProperties: false
      required: [name, set]
      properties:
        name:
          type: string
          pattern: "^[A-Za-z0-9_.+-]+$"
          description: the variant's folder name (variant~<name>)
        description: {type: string}
        knob:
          type: string
          description: the knob this variant sweeps (one curve per knob in the trade-off figure)
        value:
          description: the knob's value in this variant (label in the figure and table)
          type: [number, string, boolean]
        default:
          type: boolean
          default: false
          description: this variant is the knob's default setting (marked in the figure)
        candidate:
          type: boolean
          default: true
          description: may be recommended (false e.g. for a variant that changes what is reproduced)
        set:
          type: object
          propertyNames: {pattern: "^[A-Za-z_][A-Za-z0-9_]*(\\.[A-Za-z_][A-Za-z0-9_]*)+$"}
          not:
            anyOf:
              - required: [particles.diameter_m]
              - required: [run.seed]
              - required: [run.threads]
        diameters_um:
          description: run this variant at these sizes only (default every size of the grid)
          type: array
          minItems: 1
          uniqueItems: true
          items: {type: number, exclusiveMinimum: 0}
        seeds:
          description: run this variant with these seeds only (a subset of grid.seeds; default all)
          type: array
          minItems: 1
          uniqueItems: true
          items: {type: integer, minimum: 0}
        note:
          type: string
          description: why the variant is left out at the other sizes (quoted in the table)

  sensitivity:
    description: >
      make the one-factor-at-a-time sensitivity table and figure (workflow/rules/sensitivity.smk):
      every variant and every measurement choice against the reference variant, with standard
      errors, beside the gap to the paper's Table II
    type: object
    additionalProperties: false
    properties:
      note: {type: string, description: what the study asks (quoted nowhere; for readers)}

  tradeoff:
    description: how the variants are compared (required with `variants`)
    type: object
    additionalProperties: false
    required: [reference]
    properties:
      reference:
        type: string
        description: >
          the variant every other is compared with (the most accurate, paper-faithful
          settings); it also feeds Table II, the figures, the fits and the check
      baseline:
        type: string
        description: optional second variant that speed-ups are also quoted against (e.g. the defaults)
      thresholds:
        description: >
          a variant is within tolerance at a size when |difference of seed means| <= threshold
          and, with two or more reference seeds, <= the reference's seed std
        type: object
        additionalProperties: false
        default: {}
        properties:
          porosity: {type: number, exclusiveMinimum: 0, default: 0.01}
          coordination_mean: {type: number, exclusiveMinimum: 0, default: 0.1}
      rdf_range_d:
        description: r range (in d) of the g(r) distance (RMS and L1 of the difference)
        type: array
        minItems: 2
        maxItems: 2
        items: {type: number, minimum: 0}
        default: [0.8, 3.0]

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
        description: >
          the figures to draw (figures.smk's FIGURES). fig_force_ratio (a study sweeping
          material.hamaker_j and material.density_kg_m3 beside the sizes),
          fig_size_distribution (one sweeping particles.lognormal.geometric_std) and
          fig_finite_size (one sweeping box.width_diameters and particles.count) each bring
          their study's report section: the routes against the size route at the same force
          ratio; ε and N̄ per width and size class against the monosized packing; ε and N̄
          at each N against the scene's N, with each run's wall time
        type: array
        uniqueItems: true
        items:
          type: string
          enum: [fig02_snapshots, fig03_contact_network, fig04_porosity_vs_size, fig05_rdf,
                 fig06_angles, fig07_n_within, fig08_coordination,
                 fig09_coordination_vs_porosity, fig10_vdw_ratio_pdf, fig11_contact_ratio_pdf,
                 fig12_porosity_vs_force_ratio, fig_force_ratio, fig_size_distribution,
                 fig_finite_size]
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
      require_all:
        description: >
          the check fails at a size the paper gives no Table II value for (default: such a
          size is listed as "no reference at this size" and does not fail the check)
        type: boolean
        default: false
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
            known_disagreements:
              description: >
                sizes where this code is known to disagree with the paper beyond the tolerance,
                each with the value we measured when it was recorded and why. The row is then
                reported as a known disagreement instead of failing, but it fails if our value
                moves from the recorded one by more than `tolerance` (so CI still catches a
                change that moves the number). Never a way to hide a new disagreement.
              type: array
              items:
                type: object
                additionalProperties: false
                required: [d_um, measured, tolerance, reason]
                properties:
                  d_um: {type: number, exclusiveMinimum: 0}
                  measured: {type: number}
                  tolerance: {type: number, exclusiveMinimum: 0}
                  reason: {type: string, minLength: 10}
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
                reference_std:
                  description: >
                    the reference's own one-packing scatter σ_ref, estimated from what the paper
                    gives. It never changes the verdict: the check reports a second verdict,
                    "with the reference's scatter", at tolerance max(abs, k sqrt(s²(1 + 1/n) +
                    σ_ref²)) beside the first (our seed spread only)
                  type: object
                  additionalProperties: false
                  required: [value, source]
                  properties:
                    value: {type: number, exclusiveMinimum: 0}
                    source: {type: string, minLength: 10}
