# Two contingencies seen together at station L on the project's ATV line: an engine leak and a crack in the
# upper body panel. Handled as one operation: the panels come off once, the engine (deeper) is repaired
# first, the new panel goes on with the reassembly.
contingencies:
  - name: engine_leak
    category: part
    failed: L_screw_upper_cover
    agent: tech_L
    part: engine
    description: oil drips from the engine's crankcase gasket
    procedure: recovery_engine_leak
  - name: cracked_upper_cover
    category: part
    failed: L_screw_upper_cover
    agent: tech_L
    part: body_panels
    description: hairline crack along the upper cover's front mounting tab
    procedure: recovery_cracked_upper_cover
