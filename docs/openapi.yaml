# The console's HTTP API (mend serve), as OpenAPI 3.0. docs/console.md explains each call in prose.
openapi: 3.0.3
info:
  title: mend console
  version: "1"
  description: >
    One run of a cell, watched and reviewed over HTTP. Every /api call needs a bearer token of a role:
    viewer (read), operator (run control, events), expert (reviews, instructions). A refusal has the body
    `mend ... --json` gives for a failure, {ok: false, error: {kind, message, where?, fix?}, diagnostics}
    (docs/cli.md, "JSON shapes"); kind is a stable key beside the status: 400 bad-request (bad body or parameter), 401 unauthorized (no valid token), 403 forbidden (wrong role),
    404 not-found, 409 conflict (not now), 413 too-large (body over 64 KiB, chunked or not), 422 invalid (an
    edit that does not validate or apply); the server's own limits (docs/console.md, "Limits") give 408
    timeout (request not whole within 5 s), 414 and 431 too-large (request line over 8 KiB, head over 16 KiB
    or 64 header lines), 501 not-implemented (a transfer coding other than chunked), 503 unavailable (busy). The token is checked from the head,
    before a body is read.
servers:
  - url: http://127.0.0.1:8080
security:
  - bearer: []
components:
  securitySchemes:
    bearer: {type: http, scheme: bearer}
  schemas:
    Error:
      type: object
      properties:
        ok: {type: boolean, enum: [false]}
        error:
          type: object
          properties:
            kind: {type: string}
            message: {type: string}
            where: {type: string}
            fix: {type: string}
          required: [kind, message]
        diagnostics:
          description: each problem with its place (severity, code, message, line?, column?, node_path?, hint?)
          type: array
          items: {type: object}
      required: [ok, error, diagnostics]
    Status:
      type: object
      properties:
        phase: {type: string, enum: [idle, running, paused, review, instruction, finished, stopped]}
        now: {type: number}
        tasks_done: {type: integer}
        tasks_total: {type: integer}
        plan_makespan: {type: number, nullable: true}
        events: {type: integer}
        reviews_waiting: {type: integer}
        outcome: {type: string}
        scenario: {type: string}
        speed: {type: number}
        instruction_wanted: {type: string}
        run:
          description: the run's number in the repository's run log (mend serve --resume N continues it)
          type: integer
          nullable: true
    Node:
      description: a node of the HTN, the shape `mend show --json` gives (docs/cli.md, "JSON shapes")
      type: object
      properties:
        id: {type: string}
        path: {type: string, description: the node's address, as diagnostics' node_path give it}
        kind: {type: string, enum: [sequential, parallel, independent, atomic]}
        role:
          description: >
            what the node is to the run: original (of the cell the run started with), failed (the task a
            contingency failed), undo (a recovery's derived disassembly), redo (the redo of what it undid),
            recovery (a procedure's tasks and the groups a recovery added)
          type: string
          enum: [original, failed, undo, redo, recovery]
        line: {type: integer}
        children: {type: array, items: {$ref: '#/components/schemas/Node'}, description: composite nodes only}
        capable:
          description: atomic tasks only, the agents that can do it
          type: array
          items: {type: object, properties: {agent: {type: string}, duration: {type: object}}}
        parts: {type: array, items: {type: string}}
        status: {type: string, enum: [pending, running, done, failed], description: atomic tasks only}
        status_text: {type: string, description: 'e.g. "running on arm1 since 12 s"'}
      required: [id, path, kind, role]
    Cell:
      type: object
      properties:
        name: {type: string}
        agents:
          type: array
          items:
            type: object
            properties: {id: {type: string}, kind: {type: string}, state: {type: string}, station: {type: string}}
        tree: {$ref: '#/components/schemas/Node'}
        state:
          description: the cell clock and who is away
          type: object
          properties: {now: {type: number}, tasks: {type: object}, unavailable: {type: array, items: {type: object}}}
    TraceEvent:
      type: object
      properties:
        seq: {type: integer}
        t: {type: number}
        event: {type: string, enum: [start, done, failed, contingency, procedure, replan, agent_back, ignored, end]}
        task: {type: string}
        agent: {type: string}
        detail: {type: string}
        makespan: {type: number}
        done: {type: integer}
        total: {type: integer}
    Proposal:
      description: >
        a candidate with what approving it would do, the shape of `mend propose --json` candidates (docs/cli.md,
        "JSON shapes"): recovery is the re-plan from the moment of detection (the shape of `mend recover --json`:
        makespan, nominal_makespan, procedures with each change, undo and redo counts, ...), or null with
        recovery_error saying why it would not apply
      type: object
      properties:
        name: {type: string}
        code: {type: string}
        score: {type: number}
        valid: {type: boolean}
        example: {type: string}
        notes: {type: array, items: {type: string}}
        implausible:
          description: plausibility findings against the cell's own ranges (review.md, "Plausibility"); empty when plausible
          type: array
          items: {type: string}
        diagnostics: {type: array, items: {type: object}}
        entry: {type: integer, nullable: true}
        recovery: {type: object, nullable: true}
        recovery_error: {type: object, properties: {kind: {type: string}, message: {type: string}}}
    Review:
      description: a proposal in the inbox, with the review's own fields
      allOf:
        - {$ref: '#/components/schemas/Proposal'}
        - type: object
          properties:
            id: {type: integer}
            contingency: {type: object, description: '{name?, category?, failed?, agent?, part?, description?}'}
            state: {type: string, enum: [waiting, approved, rejected, edited]}
            reviewer: {type: string}
            reason: {type: string}
            edited: {$ref: '#/components/schemas/Proposal'}
  responses:
    Refused:
      description: refused (401, 403, 404, 409, 400, 413, or 422 for an edit that does not validate or apply)
      content: {application/json: {schema: {$ref: '#/components/schemas/Error'}}}
paths:
  /api/status:
    get:
      summary: where the run is (viewer)
      responses:
        "200": {description: the status, content: {application/json: {schema: {$ref: '#/components/schemas/Status'}}}}
        default: {$ref: '#/components/responses/Refused'}
  /api/me:
    get:
      summary: "who the token is: {name, role}, so that a client offers only what the role may do (viewer)"
      responses:
        "200":
          description: the caller
          content:
            application/json:
              schema:
                type: object
                properties: {name: {type: string}, role: {type: string, enum: [viewer, operator, expert]}}
        default: {$ref: '#/components/responses/Refused'}
  /api/cell:
    get:
      summary: "the HTN of the plan in force with each node's role and each task's status: {name, agents, tree} (viewer)"
      responses:
        "200": {description: the cell, content: {application/json: {schema: {$ref: '#/components/schemas/Cell'}}}}
        default: {$ref: '#/components/responses/Refused'}
  /api/schedule:
    get:
      summary: the plan in force, in the schedule format of docs/schedule-format.md (viewer)
      responses:
        "200": {description: the schedule, content: {application/json: {schema: {type: object}}}}
        default: {$ref: '#/components/responses/Refused'}
  /api/gantt.svg:
    get:
      summary: the plan in force as a Gantt chart with the current time marked (viewer)
      responses:
        "200": {description: the chart, content: {image/svg+xml: {schema: {type: string}}}}
        default: {$ref: '#/components/responses/Refused'}
  /api/events:
    get:
      summary: the trace after the first `since` events (viewer)
      parameters:
        - {name: since, in: query, schema: {type: integer, minimum: 0}}
      responses:
        "200":
          description: the events
          content:
            application/json:
              schema: {type: object, properties: {events: {type: array, items: {$ref: '#/components/schemas/TraceEvent'}}}}
        default: {$ref: '#/components/responses/Refused'}
    post:
      summary: report an event (the scenario's event form, without `at`); it takes effect at once (operator)
      requestBody: {required: true, content: {application/json: {schema: {type: object}}}}
      responses:
        "202": {description: accepted}
        default: {$ref: '#/components/responses/Refused'}
  /api/stream:
    get:
      summary: >
        server-sent events: `trace` per event as it happens (its `id:` is the event's seq), then `status`
        (viewer). A client that reconnects gives the last seq it saw (`since`, or the Last-Event-ID header)
        and gets the events after it.
      parameters:
        - {name: since, in: query, schema: {type: integer, minimum: 0}}
        - {name: Last-Event-ID, in: header, schema: {type: integer, minimum: 0}}
      responses:
        "200": {description: the stream, content: {text/event-stream: {schema: {type: string}}}}
        default: {$ref: '#/components/responses/Refused'}
  /api/contingencies:
    get:
      summary: "the contingencies so far: {detected, contingencies, procedures, plan_before, plan_after} (viewer)"
      responses:
        "200": {description: the contingencies, content: {application/json: {schema: {type: object}}}}
        default: {$ref: '#/components/responses/Refused'}
  /api/reviews:
    get:
      summary: the procedures shown for review, with what approving each would do (viewer)
      responses:
        "200":
          description: the reviews
          content:
            application/json:
              schema: {type: object, properties: {reviews: {type: array, items: {$ref: '#/components/schemas/Review'}}}}
        default: {$ref: '#/components/responses/Refused'}
  /api/reviews/{id}/approve:
    post:
      summary: approve a waiting procedure (expert)
      parameters: [{name: id, in: path, required: true, schema: {type: integer}}]
      requestBody: {content: {application/json: {schema: {type: object, properties: {reason: {type: string}}}}}}
      responses:
        "200": {description: 'the review, approved', content: {application/json: {schema: {$ref: '#/components/schemas/Review'}}}}
        default: {$ref: '#/components/responses/Refused'}
  /api/reviews/{id}/reject:
    post:
      summary: reject a waiting procedure (expert)
      parameters: [{name: id, in: path, required: true, schema: {type: integer}}]
      requestBody: {content: {application/json: {schema: {type: object, properties: {reason: {type: string}}}}}}
      responses:
        "200": {description: 'the review, rejected', content: {application/json: {schema: {$ref: '#/components/schemas/Review'}}}}
        default: {$ref: '#/components/responses/Refused'}
  /api/reviews/{id}/edit:
    post:
      summary: >-
        approve a changed version of a waiting procedure (expert). The code (any procedure syntax) must parse,
        validate against the cell at detection and apply; it is stored as an edit that supersedes the candidate
      parameters: [{name: id, in: path, required: true, schema: {type: integer}}]
      requestBody:
        required: true
        content:
          application/json:
            schema: {type: object, properties: {code: {type: string}, reason: {type: string}}, required: [code]}
      responses:
        "200":
          description: 'the review, its edit approved (edited: the canonical code and what it does)'
          content: {application/json: {schema: {$ref: '#/components/schemas/Review'}}}
        "422": {description: 'the edit does not validate (diagnostics: each finding with its place) or does not apply'}
        default: {$ref: '#/components/responses/Refused'}
  /api/instruction:
    post:
      summary: the instruction the console asks for when no procedure was accepted (expert)
      requestBody:
        required: true
        content: {application/json: {schema: {type: object, properties: {text: {type: string}}, required: [text]}}}
      responses:
        "202": {description: accepted}
        default: {$ref: '#/components/responses/Refused'}
  /api/run/{action}:
    post:
      summary: "run control (operator): stop ends the run where it is and the console with it; a logged run that was stopped before its end is continued by mend serve --resume N"
      parameters: [{name: action, in: path, required: true, schema: {type: string, enum: [start, pause, resume, stop]}}]
      responses:
        "200": {description: the status after it, content: {application/json: {schema: {$ref: '#/components/schemas/Status'}}}}
        default: {$ref: '#/components/responses/Refused'}
  /api/repository:
    get:
      summary: the approved procedures most like the words (viewer)
      parameters: [{name: q, in: query, schema: {type: string}}]
      responses:
        "200":
          description: 'the matches, best first, each {rank, score, ..., entry}: the shapes of `mend repo search --json`'
          content: {application/json: {schema: {type: object, properties: {matches: {type: array, items: {type: object}}}}}}
        default: {$ref: '#/components/responses/Refused'}
