# What the authors' file format cannot say about their ATV cell, written by us so mend can derive the
# disassembly for the paper's case study: which tasks install which part, the contingency cell, and how
# work is undone. Used with: mend recover ... --rules rules.yaml
mend_rules: 1
parts:
  - {id: engine, description: "the engine, mounted on the chassis at station A"}
  - {id: upper_cover, description: "the upper body cover, fitted over the engine bay at station G"}
task_parts:
  stationA_insert_engine_on_chassis: [engine]
  stationG_pick_upper_cover: [upper_cover]
  stationG_insert_upper_cover: [upper_cover]
  stationG_fasten_upper_cover1: [upper_cover]
  stationG_fasten_upper_cover2: [upper_cover]
  stationG_fasten_upper_cover3: [upper_cover]
  stationG_fasten_upper_cover4: [upper_cover]
stations:
  - {id: contingency_cell, contingency: true}
disassembly:
  inverse_verbs: {insert: remove, fasten: unfasten, screw: unscrew, place: pick, pick: ""}
  agent: contingency_H          # the contingency cell's human dismantles
  duration_factor: 1.0
  scope: subassembly
  access:
    - {part: engine, covered_by: [upper_cover]}   # the engine is reached by taking the upper cover off
  transfer_duration: 25         # m1's trip to or from the contingency cell (as its station moves)
