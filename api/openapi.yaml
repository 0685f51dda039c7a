openapi: 3.0.3
info:
  title: airetd
  version: "1"
  description: >
    The Airet service: the reasoner's answers, fault and repair reports (journalled before they
    are acknowledged), typed knowledge reads and updates, live events and metrics. See
    docs/service.md. Every error is a 4xx (never a 5xx for a bad request) with the one error
    document of the `airet` command line.
servers:
  - url: http://127.0.0.1:8787
  - url: https://127.0.0.1:8787
    description: "With tls (certificate, key) configured, or --tls-cert and --tls-key."
security:
  - bearer: []
components:
  securitySchemes:
    bearer:
      type: http
      scheme: bearer
      description: >
        Tokens from the --token-file (owner-only). Writes always need one; reads need one unless
        open_reads is configured. /v1/health never does.
  headers:
    KnowledgeVersion:
      description: The knowledge version the answer was computed on.
      schema: {type: integer, minimum: 0}
  responses:
    Error:
      description: >
        What is wrong: 400 malformed (bad JSON, a missing, wrongly typed or unknown field),
        401 no valid token, 404 unknown resource or name in the path, 405 wrong method,
        413 body too large, 415 not application/json, 422 well formed but refused (an unknown
        name, a value `airet kb check` would reject), 431 headers too large.
      content:
        application/json:
          schema: {$ref: "#/components/schemas/Error"}
  schemas:
    Error:
      type: object
      required: [error]
      properties:
        error:
          type: object
          required: [kind, message, file, line, column]
          properties:
            kind: {type: string, example: request, description: "request, auth, query, knowledge, ..."}
            message: {type: string}
            file: {type: string, nullable: true}
            line: {type: integer, nullable: true}
            column: {type: integer, nullable: true}
            diagnostics:
              type: array
              items: {type: string}
              description: For a refused knowledge update, the `kb check` errors it would add.
    ReasonRequest:
      type: object
      additionalProperties: false
      required: [robot, task, object]
      properties:
        robot: {type: string, example: Tiago2}
        task: {type: string, enum: [pick, place, move]}
        object: {type: string, example: CerealBox1}
        target: {type: string, nullable: true, example: ShelfA2}
    Answer:
      type: object
      description: Exactly the document of `airet reason --json` (docs/reasoner.md).
      required: [query, actions, idle, elapsed_us]
      properties:
        query: {type: object}
        actions:
          type: array
          items:
            type: object
            properties:
              id: {type: string, nullable: true}
              action_type: {type: string, nullable: true}
              arm: {type: string, nullable: true}
              side: {type: string, nullable: true}
              gripper: {type: string, nullable: true}
              gripper_type: {type: string, nullable: true}
              feasible: {type: boolean}
              decidable: {type: boolean}
              prior: {type: number}
              violations: {type: array, items: {type: object}}
              factors: {type: array, items: {type: object}}
        idle: {type: object, properties: {prior: {type: number}}}
        elapsed_us: {type: number}
    ComponentRequest:
      type: object
      additionalProperties: false
      required: [component]
      properties:
        component: {type: string, example: ServomotorLeftTiago1}
        out_of_service:
          type: boolean
          description: "Faults only: known unusable (airet:OutOfService) rather than failed."
    ChangedAction:
      type: object
      properties:
        robot: {type: string}
        task: {type: string}
        object: {type: string}
        action: {type: string}
        before:
          nullable: true
          type: object
          properties: {feasible: {type: boolean}, prior: {type: number}}
        after:
          type: object
          properties: {feasible: {type: boolean}, prior: {type: number}}
    Report:
      type: object
      properties:
        component: {type: string}
        health: {type: string, enum: [Failed, OutOfService, Healthy]}
        changed: {type: boolean}
        knowledge_version: {type: integer}
        journal: {type: string}
        changed_actions:
          type: array
          description: The answers already asked for whose actions changed feasibility or prior.
          items: {$ref: "#/components/schemas/ChangedAction"}
    Individual:
      type: object
      description: The document of `airet kb show --json`.
      properties:
        name: {type: string}
        iri: {type: string}
        most_specific_types: {type: array, items: {type: string}}
        facts:
          type: array
          items:
            type: object
            properties:
              property: {type: string}
              value: {type: string}
              term: {type: string}
              inferred: {type: boolean}
              source: {type: string}
    ValueRequest:
      type: object
      additionalProperties: false
      required: [value]
      properties:
        value:
          oneOf: [{type: string}, {type: number}, {type: boolean}]
          description: As `airet kb set` takes VALUE (typed by the property's range).
        mode: {type: string, enum: [set, add, remove], default: set}
    Update:
      type: object
      properties:
        subject: {type: string}
        property: {type: string}
        value: {type: string}
        mode: {type: string}
        changed: {type: boolean}
        version: {type: integer}
        journal: {type: string}
        changed_actions: {type: array, items: {$ref: "#/components/schemas/ChangedAction"}}
    AifStepRequest:
      type: object
      additionalProperties: false
      required: [model]
      properties:
        model:
          type: object
          description: >
            The model document `airet aif --model FILE` reads (docs/inference.md; pymdp 0.0.7.1
            conventions): A, B, C?, D?, E?, pA?, pB?, pD?, policies?, params?, obs, actions_taken?,
            learn?. Checked by the engine's reader; an invalid one is a 422 naming the JSON path
            ("A[0][:][0]: column sums to 0.6, not 1").
        observations:
          type: array
          maxItems: 1000
          description: One list of modality outcome indices per step; replaces the model's obs.
          items: {type: array, items: {type: integer, minimum: 0}}
    AifRun:
      type: object
      description: The document of `airet aif --json`.
      properties:
        policies: {type: array, items: {type: array, items: {type: array, items: {type: integer}}}}
        steps:
          type: array
          items:
            type: object
            properties:
              qs: {type: array, items: {type: array, items: {type: number}}}
              fpi_iterations: {type: integer}
              neg_efe: {type: array, items: {type: number}}
              q_pi: {type: array, items: {type: number}}
              action: {type: array, items: {type: integer}}
              action_taken: {type: array, items: {type: integer}}
    MissionRequest:
      type: object
      additionalProperties: false
      required: [tree]
      properties:
        tree: {type: string, example: pick.xml, description: "A tree under the served trees folder (no '..')."}
        world: {type: string, default: airlab/world.yaml, description: A world file under the served worlds folder.}
        robot: {type: string, default: Tiago1}
        seed: {type: integer, default: 1}
        mode: {type: string, enum: [airet, baseline], default: airet}
        object: {type: string, description: Set on the root blackboard.}
        target: {type: string}
        location: {type: string}
        time_budget_s: {type: number, default: 300, description: Simulated seconds.}
        tick_ms: {type: integer, default: 0, maximum: 1000, description: Wall-clock pause between ticks, to watch a mission.}
    Mission:
      type: object
      properties:
        id: {type: string, example: m1}
        state: {type: string, enum: [running, SUCCESS, FAILURE, TIMEOUT, stopped, error]}
        running: {type: boolean}
        knowledge_version: {type: integer, description: The knowledge version the mission started from.}
        ticks: {type: integer}
        sim_time: {type: number}
        request: {$ref: "#/components/schemas/MissionRequest"}
        result: {type: object, description: "The harness's mission result (status, actions, damaged, ...), once ended."}
        error: {type: string}
paths:
  /v1/missions:
    get:
      summary: Every mission remembered (the running ones and the last finished ones).
      responses:
        "200":
          description: The missions.
          content:
            application/json:
              schema:
                type: object
                properties:
                  missions: {type: array, items: {$ref: "#/components/schemas/Mission"}}
        default: {$ref: "#/components/responses/Error"}
    post:
      summary: Start a tree on the simulator from the current knowledge version (write token).
      description: >
        The tree and world are loaded and checked first (a bad one is a 422 with FILE:LINE); the
        trial then runs on a thread of its own. At most 2 missions run at once (429 beyond).
        Progress goes to /v1/events as `mission` events. The mission's own knowledge updates stay
        in the mission; the service's knowledge and journal are untouched.
      requestBody:
        required: true
        content:
          application/json:
            schema: {$ref: "#/components/schemas/MissionRequest"}
      responses:
        "201":
          description: Started.
          content:
            application/json:
              schema: {$ref: "#/components/schemas/Mission"}
        default: {$ref: "#/components/responses/Error"}
  /v1/missions/{id}:
    parameters:
      - {name: id, in: path, required: true, schema: {type: string, example: m1}}
    get:
      summary: A mission's status.
      responses:
        "200":
          description: Its status.
          content:
            application/json:
              schema: {$ref: "#/components/schemas/Mission"}
        default: {$ref: "#/components/responses/Error"}
    delete:
      summary: Stop a mission (write token); answers once it has stopped.
      responses:
        "200":
          description: Its final status (state "stopped" when it was still running).
          content:
            application/json:
              schema: {$ref: "#/components/schemas/Mission"}
        default: {$ref: "#/components/responses/Error"}
  /v1/aif/step:
    post:
      summary: The active-inference engine on a model, as `airet aif --json` (stateless).
      description: >
        Runs off the io threads, one run at a time; at most 1000 steps per request; the body
        limit (64 KiB by default) bounds the model. Needs a read token unless open_reads.
      requestBody:
        required: true
        content:
          application/json:
            schema: {$ref: "#/components/schemas/AifStepRequest"}
      responses:
        "200":
          description: Every step's posterior over states and policies and the action.
          content:
            application/json:
              schema: {$ref: "#/components/schemas/AifRun"}
        default: {$ref: "#/components/responses/Error"}
  /v1/health:
    get:
      summary: Live and ready (the knowledge is loaded and the port bound).
      security: []
      responses:
        "200":
          description: Ready.
          content:
            application/json:
              schema:
                type: object
                properties:
                  live: {type: boolean}
                  ready: {type: boolean}
                  knowledge_version: {type: integer}
  /v1/reason:
    post:
      summary: The reasoner's answer for one query, as `airet reason --json`.
      requestBody:
        required: true
        content:
          application/json:
            schema: {$ref: "#/components/schemas/ReasonRequest"}
      responses:
        "200":
          description: The answer, computed on one knowledge version.
          headers: {X-Knowledge-Version: {$ref: "#/components/headers/KnowledgeVersion"}}
          content:
            application/json:
              schema: {$ref: "#/components/schemas/Answer"}
        default: {$ref: "#/components/responses/Error"}
  /v1/faults:
    post:
      summary: A fault report (airet:hasHealth airet:Failed), journalled (fsync) before the 200.
      requestBody:
        required: true
        content:
          application/json:
            schema: {$ref: "#/components/schemas/ComponentRequest"}
      responses:
        "200":
          description: Applied and journalled.
          content:
            application/json:
              schema: {$ref: "#/components/schemas/Report"}
        default: {$ref: "#/components/responses/Error"}
  /v1/repairs:
    post:
      summary: The component works again (airet:hasHealth airet:Healthy), journalled.
      requestBody:
        required: true
        content:
          application/json:
            schema:
              type: object
              additionalProperties: false
              required: [component]
              properties:
                component: {type: string}
      responses:
        "200":
          description: Applied and journalled.
          content:
            application/json:
              schema: {$ref: "#/components/schemas/Report"}
        default: {$ref: "#/components/responses/Error"}
  /v1/knowledge/{individual}:
    get:
      summary: What is known about an individual, as `airet kb show --json`.
      parameters:
        - {name: individual, in: path, required: true, schema: {type: string}, example: CerealBox1}
      responses:
        "200":
          description: Asserted and inferred facts.
          headers: {X-Knowledge-Version: {$ref: "#/components/headers/KnowledgeVersion"}}
          content:
            application/json:
              schema: {$ref: "#/components/schemas/Individual"}
        default: {$ref: "#/components/responses/Error"}
  /v1/knowledge/{individual}/{property}:
    put:
      summary: A typed update with the validation of `airet kb set`, journalled before the 200.
      parameters:
        - {name: individual, in: path, required: true, schema: {type: string}, example: CerealBox1}
        - {name: property, in: path, required: true, schema: {type: string}, example: "airet:width"}
      requestBody:
        required: true
        content:
          application/json:
            schema: {$ref: "#/components/schemas/ValueRequest"}
      responses:
        "200":
          description: Applied (or already so) and journalled.
          content:
            application/json:
              schema: {$ref: "#/components/schemas/Update"}
        default: {$ref: "#/components/responses/Error"}
  /v1/events:
    get:
      summary: Server-Sent Events of decisions, faults, repairs and knowledge changes.
      description: >
        Each event has an increasing `id`; reconnect with `Last-Event-ID` (or `?after=ID`) to
        get what was missed while the log (8192 events) still holds it; an `event: gap` says
        some were dropped. Without either, the stream starts with the next event.
      parameters:
        - {name: Last-Event-ID, in: header, required: false, schema: {type: integer}}
        - {name: after, in: query, required: false, schema: {type: integer}}
      responses:
        "200":
          description: "text/event-stream: `id: N`, `event: decision|fault|repair|knowledge`, `data: {json}`."
          content:
            text/event-stream:
              schema: {type: string}
        default: {$ref: "#/components/responses/Error"}
  /metrics:
    get:
      summary: Prometheus text format (requests and latencies by route, knowledge version, cache).
      responses:
        "200":
          description: Exposition format 0.0.4.
          content:
            text/plain:
              schema: {type: string}
        default: {$ref: "#/components/responses/Error"}
