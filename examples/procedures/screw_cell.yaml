# A small cell with the agents the paper's Figs. 5 and 6 use (H, r1) plus a mobile platform (m1) and a
# second robot (r2), on two stations: the procedures in this folder apply to it.
mend: 1
name: screw_cell
stations:
  - {id: A, contingency: false}
  - {id: C, contingency: true}
agents:
  - {id: H, kind: human, station: A}
  - {id: r1, kind: robot, station: A}
  - {id: r2, kind: robot, station: A}
  - {id: m1, kind: mobile}
htn:
  id: assembly
  type: sequential
  children:
    - id: bring_plate
      type: atomic
      agents: {m1: 20}
    - id: fasten_cover
      type: sequential
      children:
        - id: place_cover
          type: atomic
          agents: {r1: 6, H: 9}
        - id: insert_screw1
          type: atomic
          agents: {r1: 5}
        - id: screw_screw1
          type: atomic
          agents: {r2: 7}
    - id: inspect_cover
      type: atomic
      agents: {H: 10}
