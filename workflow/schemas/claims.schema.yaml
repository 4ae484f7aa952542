$schema: "https://json-schema.org/draft/2020-12/schema"
description: >
  The claims table's frozen rules (workflow/config/claims.yaml). Checked by validate() in
  workflow/rules/paper_common.smk, and by paper_claims.py's own reader for the keys it uses.
type: object
additionalProperties: false
required: [intervals, windows, fit, branches, values, transitions, calibration]

$defs:
  rho: {type: number, minimum: 0, maximum: 0.75}
  interval:
    type: array
    items: {$ref: "#/$defs/rho"}
    minItems: 2
    maxItems: 2
  probability: {type: number, minimum: 0, maximum: 1}
  branch: {type: string, enum: [ls_arrested, ls_jammed, jt_disordered, jt_crystallised]}
  pairs:
    type: array
    items: {type: array, items: {$ref: "#/$defs/branch"}, minItems: 2, maxItems: 2}
  positive: {type: number, exclusiveMinimum: 0}
  count: {type: integer, minimum: 1}
  level_map:
    type: object
    minProperties: 1
    additionalProperties: {$ref: "#/$defs/positive"}
  levels:
    type: object
    additionalProperties: false
    required: [nulls, alternatives]
    properties:
      nulls: {$ref: "#/$defs/level_map"}
      alternatives: {$ref: "#/$defs/level_map"}
  transition:
    type: object
    additionalProperties: false
    required: [column, interval, window, sign, kind, size]
    properties:
      column: {type: string, enum: [p2, p3, p4, p5, delta, sigma_v, k_moment, chi_moment]}
      interval: {type: string, enum: [rlp, rlp_pq, rcp]}
      window: {type: string, enum: [rlp, rcp]}
      sign: {type: integer, enum: [-1, 0, 1]}
      kind: {type: string, enum: [jump, kink]}
      size: {type: number}

properties:
  intervals:
    type: object
    additionalProperties: false
    required: [rlp, rlp_pq, rcp, kauzmann]
    properties:
      rlp: {$ref: "#/$defs/interval"}
      rlp_pq: {$ref: "#/$defs/interval"}
      rcp: {$ref: "#/$defs/interval"}
      kauzmann: {$ref: "#/$defs/interval"}
  windows:
    type: object
    additionalProperties: false
    required: [rlp, rcp]
    properties:
      rlp: {$ref: "#/$defs/interval"}
      rcp: {$ref: "#/$defs/interval"}
  fit:
    type: object
    additionalProperties: false
    required: [min_side, reach, sharp_z, partly_z, draws, seed, student_t]
    properties:
      min_side: {type: integer, minimum: 2}
      reach: {type: integer, minimum: 2}
      sharp_z: {$ref: "#/$defs/positive"}
      partly_z: {$ref: "#/$defs/positive"}
      draws: {type: integer, minimum: 100}
      seed: {type: integer, minimum: 0}
      student_t: {type: boolean}
  branches:
    type: object
    additionalProperties: false
    required: [names, crystalline_threshold, between_min_points, equal_density]
    properties:
      equal_density:
        type: object
        additionalProperties: false
        properties:
          rlp: {$ref: "#/$defs/pairs"}
          rlp_pq: {$ref: "#/$defs/pairs"}
          rcp: {$ref: "#/$defs/pairs"}
      between_min_points: {$ref: "#/$defs/count"}
      names:
        type: array
        items: {type: string, enum: [ls_arrested, ls_jammed, jt_disordered, jt_crystallised]}
        minItems: 4
        uniqueItems: true
      crystalline_threshold: {$ref: "#/$defs/probability"}
  values:
    type: object
    additionalProperties: false
    required: [poisson_k, poisson_rel_tol, z_agree, z_near, linear_r2, jammed_k, k_range, ks_max, collapse_p,
               collapse_drift, share_reproduced, share_partly, dense_from, experiment_z, fcc, ls_range, range_tol]
    properties:
      poisson_k: {$ref: "#/$defs/positive"}
      poisson_rel_tol: {$ref: "#/$defs/probability"}
      z_agree: {$ref: "#/$defs/positive"}
      z_near: {$ref: "#/$defs/positive"}
      linear_r2: {$ref: "#/$defs/probability"}
      jammed_k: {type: array, items: {$ref: "#/$defs/positive"}, minItems: 2, maxItems: 2}
      k_range: {type: array, items: {$ref: "#/$defs/positive"}, minItems: 2, maxItems: 2}
      ks_max: {$ref: "#/$defs/probability"}
      collapse_p: {$ref: "#/$defs/probability"}
      collapse_drift: {$ref: "#/$defs/positive"}
      share_reproduced: {$ref: "#/$defs/probability"}
      share_partly: {$ref: "#/$defs/probability"}
      dense_from: {$ref: "#/$defs/rho"}
      experiment_z: {$ref: "#/$defs/positive"}
      fcc: {$ref: "#/$defs/rho"}
      ls_range: {$ref: "#/$defs/interval"}
      range_tol: {$ref: "#/$defs/positive"}
  transitions:
    type: object
    minProperties: 1
    additionalProperties: {$ref: "#/$defs/transition"}
  calibration:
    type: object
    additionalProperties: false
    required: [simulations, scan_simulations, scan_factors, interval_draws, seed, max_false_reproduced, min_power,
               claims]
    properties:
      simulations: {$ref: "#/$defs/count"}
      scan_simulations: {$ref: "#/$defs/count"}
      scan_factors: {type: array, items: {$ref: "#/$defs/positive"}, minItems: 1}
      interval_draws: {type: integer, minimum: 0}
      seed: {type: integer, minimum: 0}
      max_false_reproduced: {$ref: "#/$defs/probability"}
      min_power: {$ref: "#/$defs/probability"}
      claims:
        type: object
        additionalProperties: false
        required: [k_poisson, k_jammed_range, collapse, kglob_peak, chi_coincide_rcp]
        properties:
          k_poisson: {$ref: "#/$defs/levels"}
          k_jammed_range: {$ref: "#/$defs/levels"}
          collapse: {type: object, additionalProperties: false}
          kglob_peak:
            type: object
            additionalProperties: false
            required: [size]
            properties:
              size: {$ref: "#/$defs/positive"}
          chi_coincide_rcp:
            type: object
            additionalProperties: false
            required: [offset_widths]
            properties:
              offset_widths: {$ref: "#/$defs/positive"}
