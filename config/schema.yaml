$schema: "http://json-schema.org/draft-07/schema#"
description: The workflow's configuration (config/config.yaml).
type: object
definitions:
  length:
    type: number
    exclusiveMinimum: 0
  time:
    type: number
    minimum: 0
  seeds:
    type: array
    items: {type: integer, minimum: 0}
    minItems: 1
    uniqueItems: true
  run_name:
    type: string
    pattern: "^[a-z][a-z0-9_.]*$"
  # the settings of a scale that a run may set for itself (a scale's `runs`)
  settings: &settings
    width3d: {$ref: "#/definitions/length"}
    width2d: {$ref: "#/definitions/length"}
    width_sweep: {$ref: "#/definitions/length"}
    height: {$ref: "#/definitions/length"}
    warmup3d: {$ref: "#/definitions/time"}
    duration3d: {$ref: "#/definitions/length"}
    warmup2d: {$ref: "#/definitions/time"}
    duration2d: {$ref: "#/definitions/length"}
    warmup_sweep: {$ref: "#/definitions/time"}
    duration_sweep: {$ref: "#/definitions/length"}
    seeds: {$ref: "#/definitions/seeds"}
    seeds3d: {$ref: "#/definitions/seeds"}
    seeds_sweep: {$ref: "#/definitions/seeds"}
    checkpoint: {$ref: "#/definitions/length"}
    reentry: {type: string}
properties:
  scale:
    type: string
    default: quick
  variant:
    type: string
    default: ""
  scales:
    type: object
    minProperties: 1
    propertyNames: {pattern: "^[a-z][a-z0-9_]*$"}
    additionalProperties:
      type: object
      required: [width3d, width2d, width_sweep, height, warmup3d, duration3d, warmup2d,
                 duration2d, warmup_sweep, duration_sweep, seeds, seeds3d, seeds_sweep, sweep]
      properties:
        <<: *settings
        sweep:
          type: array
          items: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
          minItems: 1
          uniqueItems: true
        skip:
          type: array
          items: {$ref: "#/definitions/run_name"}
        runs:
          type: object
          propertyNames: {$ref: "#/definitions/run_name"}
          additionalProperties:
            type: object
            properties: *settings
            additionalProperties: false
      additionalProperties: false
  reentry:
    type: string
    default: line
  reentry_rules:
    type: object
    minProperties: 1
    propertyNames: {pattern: "^[a-z][a-z0-9_]*$"}
    additionalProperties:
      type: array
      items: {type: string, pattern: "^[A-Za-z0-9_-]+(\\.[A-Za-z0-9_-]+)*=.+$"}
  variants:
    type: object
    default: {}
    # not the names of the folders of results/<scale>/
    propertyNames:
      pattern: "^[a-z][a-z0-9_]*$"
      not: {enum: [scenes, runs, reduced, logs, benchmarks, numbers, figures, committed]}
    additionalProperties:
      type: object
      required: [runs]
      anyOf: [{required: [set]}, {required: [settings]}]
      properties:
        runs:
          type: array
          items: {$ref: "#/definitions/run_name"}  # or `all`
          minItems: 1
          uniqueItems: true
        set:
          type: array
          items: {type: string, pattern: "^[A-Za-z0-9_-]+(\\.[A-Za-z0-9_-]+)*=.+$"}
          minItems: 1
        # the scale's settings the variant's runs replace (sizes, lengths, seeds)
        settings:
          type: object
          properties: *settings
          additionalProperties: false
          minProperties: 1
      additionalProperties: false
  # the variants the target `claims` runs at the long scale (figures/claims.py)
  claims:
    type: array
    default: []
    items: {type: string}
    uniqueItems: true
  cluster:
    type: object
    default: {}
    properties:
      margin: {type: number, exclusiveMinimum: 0, default: 2.0}
      min_runtime: {type: integer, minimum: 1, default: 10}
      default_runtime:
        type: object
        additionalProperties: {type: integer, minimum: 1}
        default: {}
      max_runtime: {type: [integer, "null"], minimum: 1, default: null}
      mem_mb: {type: integer, minimum: 1, default: 4000}
      native: {type: boolean, default: true}
    additionalProperties: false
required: [scale, scales]
additionalProperties: false
