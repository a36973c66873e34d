# A small cell written for mend: two robot arms and a technician fit a bracket and a cover to a base plate.
# Seven tasks under all three composite kinds; some tasks can go to more than one agent, and the
# technician's times are random (the planner uses their means). Durations are seconds.
mend: 1
name: bracket_cell

stations:
  - {id: bench, contingency: false}

agents:
  - {id: arm1, kind: robot, station: bench}
  - {id: arm2, kind: robot, station: bench}
  - {id: tech, kind: human, station: bench}

parts:
  - {id: base, state: ok, description: "aluminium base plate"}
  - {id: bracket, state: ok, description: "L-shaped steel bracket"}
  - {id: cover, state: ok, description: "plastic cover"}

htn:
  id: bracket_assembly
  type: sequential
  children:
    # fetching the parts: no ordering between the two picks
    - id: fetch_parts
      type: parallel
      children:
        - id: pick_base
          type: atomic
          agents: {arm1: 4}
          parts: [base]
        - id: pick_bracket
          type: atomic
          agents: {arm2: 3, tech: {dist: uniform, low: 4, high: 6}}
          parts: [bracket]
    - id: place_bracket
      type: atomic
      agents: {arm1: 5, arm2: 6}
      parts: [bracket, base]
    # both bolts go through the same fixture: one at a time, in either order
    - id: bolt_bracket
      type: independent
      children:
        - id: fasten_bolt_left
          type: atomic
          agents: {arm1: 6, tech: {dist: normal, mean: 8, stddev: 1}}
          parts: [bracket]
        - id: fasten_bolt_right
          type: atomic
          agents: {arm2: 6, tech: {dist: normal, mean: 8, stddev: 1}}
          parts: [bracket]
    - id: finish
      type: sequential
      children:
        - id: place_cover
          type: atomic
          agents: {tech: {dist: lognormal, mean: 10, stddev: 2}}
          parts: [cover]
        - id: inspect
          type: atomic
          agents: {tech: 7}

disassembly:
  inverse_verbs: {place: pick, fasten: unfasten}
  agent: tech
  duration_factor: 1.0
  access:
    - {part: bracket, covered_by: [cover]}
