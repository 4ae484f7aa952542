$schema: "https://json-schema.org/draft/2020-12/schema"
description: >
  The workflow's configuration after merging workflow/config/config.yaml, the chosen profile and --config.
  Checked by validate() in workflow/rules/config.smk before any rule is defined.
type: object
additionalProperties: false
required: [profile, seed, granpack, vmin, bootstrap, cna, voronoi, lines, experiments, stability,
           precision, static, global, speed, cost]

$defs:
  count: {type: integer, minimum: 1}
  size: {type: integer, minimum: 2}
  rate: {type: number, exclusiveMinimum: 0}
  fraction: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 0.74}
  rates: {type: array, items: {$ref: "#/$defs/rate"}, minItems: 1, uniqueItems: true}
  sizes: {type: array, items: {$ref: "#/$defs/size"}, minItems: 1, uniqueItems: true}
  target:
    type: object
    additionalProperties: false
    required: [quantity, se, relative]
    properties:
      quantity: {type: string}
      se: {type: number, exclusiveMinimum: 0}
      relative: {type: boolean}

properties:
  profile: {type: string, enum: [smoke, default, paper]}
  seed: {type: integer, minimum: 0}
  granpack: {type: string}
  vmin: {type: number, exclusiveMinimum: 0}
  bootstrap:
    type: object
    additionalProperties: false
    required: [resamples, seed]
    properties:
      resamples: {type: integer, minimum: 100}
      seed: {type: integer, minimum: 0}
  cna:
    type: object
    additionalProperties: false
    required: [cutoff, sweep]
    properties:
      cutoff: {type: number, minimum: 1.0, maximum: 2.0}
      sweep: {type: array, items: {type: number, minimum: 1.0, maximum: 2.0}, minItems: 2, uniqueItems: true}
  voronoi:
    type: object
    additionalProperties: false
    required: [margin, volumes_dataset]
    properties:
      margin: {type: number, minimum: 0}
      volumes_dataset: {type: string}
  lines:
    type: object
    additionalProperties: false
    required: [rlp, rcp]
    properties:
      rlp: {$ref: "#/$defs/fraction"}
      rcp: {$ref: "#/$defs/fraction"}
  experiments:
    type: array
    items:
      type: object
      additionalProperties: false
      required: [name, label, path, sha256, boundary, diameter]
      properties:
        name: {type: string, pattern: "^[a-z0-9_]+$"}
        label: {type: string}
        path: {type: string}
        sha256: {type: [string, "null"], pattern: "^[0-9a-f]{64}$"}
        sums: {type: string}
        boundary: {type: string, enum: [bounded, periodic]}
        box: {type: number, exclusiveMinimum: 0}
        diameter: {type: number, exclusiveMinimum: 0}
        columns: {type: string, pattern: "^[a-z_]+(,[a-z_]+)+$"}
  stability:
    type: object
    additionalProperties: false
    required: [fcc, ls_pressure, jt_contraction]
    properties:
      fcc:
        type: object
        additionalProperties: false
        required: [cells, jitters, tolerance, seed]
        properties:
          cells: {type: integer, minimum: 3}
          jitters: {type: array, items: {type: number, minimum: 0, maximum: 0.01}, minItems: 1, uniqueItems: true}
          tolerance:
            type: object
            additionalProperties: false
            required: [base, voropp_printed, per_jitter]
            properties:
              base: {type: number, exclusiveMinimum: 0}
              voropp_printed: {type: number, exclusiveMinimum: 0}
              per_jitter: {type: number, minimum: 0}
          seed: {type: integer, minimum: 0}
      ls_pressure:
        type: object
        additionalProperties: false
        required: [n, rate, pressures]
        properties:
          n: {$ref: "#/$defs/size"}
          rate: {$ref: "#/$defs/rate"}
          pressures: {type: array, items: {type: number, exclusiveMinimum: 1}, minItems: 1, uniqueItems: true}
      jt_contraction:
        type: object
        additionalProperties: false
        required: [n, contractions]
        properties:
          n: {$ref: "#/$defs/size"}
          contractions: {$ref: "#/$defs/rates"}
  # One target per figure the registry gives a precision check (workflow/config/figures.yaml: precision);
  # config.smk checks that the keys are exactly those figures.
  precision:
    type: object
    minProperties: 1
    additionalProperties: {$ref: "#/$defs/target"}
  precision_above_rcp:
    type: object
    additionalProperties: false
    required: [from, level, se_of_change]
    properties:
      from: {$ref: "#/$defs/fraction"}
      level: {type: array, items: {$ref: "#/$defs/fraction"}, minItems: 2, maxItems: 2}
      se_of_change: {type: number, exclusiveMinimum: 0, maximum: 1}
  static:
    type: object
    additionalProperties: false
    required: [n, ls_jammed, ls_arrested, jt, poisson, distributions]
    properties:
      n: {$ref: "#/$defs/size"}
      # Replicates at single points instead of their series' count, keyed as results/tables/precision.tsv
      # names them ("ls_jammed:0.001", "jt:0.01", "jt:3e-06@0.85"); every key must name a point of the profile.
      replicates_at:
        type: object
        propertyNames: {pattern: "^(ls_jammed|ls_arrested|jt):[0-9.e+-]+(@[0-9.]+)?$"}
        additionalProperties: {type: integer, minimum: 2}
      ls_jammed:
        type: object
        additionalProperties: false
        required: [rates, replicates]
        properties:
          rates: {$ref: "#/$defs/rates"}
          replicates: {type: integer, minimum: 2}
      ls_arrested:
        type: object
        additionalProperties: false
        required: [rate, fractions, replicates]
        properties:
          rate: {$ref: "#/$defs/rate"}
          fractions: {type: array, items: {type: number, exclusiveMinimum: 0, maximum: 0.64}, minItems: 1, uniqueItems: true}
          replicates: {type: integer, minimum: 2}
      jt:
        type: object
        additionalProperties: false
        required: [n, contractions, replicates]
        properties:
          n: {$ref: "#/$defs/size"}
          contractions: {$ref: "#/$defs/rates"}        # from the generator's initial fraction (0.74)
          replicates: {type: integer, minimum: 2}
          annealed:                                    # more contractions, from a higher initial fraction
            type: object
            additionalProperties: false
            required: [initial_fraction, contractions]
            properties:
              initial_fraction: {type: number, exclusiveMinimum: 0.74, maximum: 1}
              contractions: {$ref: "#/$defs/rates"}
      poisson:
        type: object
        additionalProperties: false
        required: [n, replicates]
        properties:
          n: {$ref: "#/$defs/size"}
          replicates: {type: integer, minimum: 2}
      distributions:
        type: array
        items: {type: string, pattern: "^(poisson|ls_jammed:[0-9.e+-]+|ls_arrested:[0-9.e+-]+|jt:[0-9.e+-]+(@[0-9.]+)?|exp:[a-z0-9_]+)$"}
  global:
    type: object
    additionalProperties: false
    required: [sizes, rates, runs]
    properties:
      sizes: {$ref: "#/$defs/sizes"}
      rates: {$ref: "#/$defs/rates"}
      runs: {type: integer, minimum: 3}
      # Runs at single (N, G) instead of `runs`, keyed as results/tables/precision.tsv names them
      # ("N=200:G=0.001"); every key must name a point of the profile.
      runs_at:
        type: object
        propertyNames: {pattern: "^N=[0-9]+:G=[0-9.e+-]+$"}
        additionalProperties: {type: integer, minimum: 3}
  speed:
    type: object
    additionalProperties: false
    required: [arrest_rates, sizes, runs]
    properties:
      arrest_rates:
        type: object
        additionalProperties: false
        required: [fraction, rates, replicates]
        properties:
          fraction: {$ref: "#/$defs/fraction"}
          rates: {$ref: "#/$defs/rates"}
          replicates: {type: integer, minimum: 2}
      sizes:
        type: object
        additionalProperties: false
        required: [rate, sizes, replicates]
        properties:
          rate: {$ref: "#/$defs/rate"}
          sizes: {$ref: "#/$defs/sizes"}
          replicates: {type: integer, minimum: 2}
      runs:
        type: object
        additionalProperties: false
        required: [n, rate, counts]
        properties:
          n: {$ref: "#/$defs/size"}
          rate: {$ref: "#/$defs/rate"}
          counts: {type: array, items: {type: integer, minimum: 2}, minItems: 2, uniqueItems: true}
  cost:
    type: object
    additionalProperties: false
    required: [model, time_margin, memory_margin, job_overhead_s, job_overhead_mb]
    properties:
      model: {type: string}
      time_margin: {type: number, minimum: 1}
      memory_margin: {type: number, minimum: 1}
      job_overhead_s: {type: number, minimum: 0}
      job_overhead_mb: {type: number, minimum: 0}
