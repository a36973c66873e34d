# On the project's ATV line: oil is seen under the engine at station L, after the upper cover has been
# placed and before it is screwed down. The engine sits under the body panels, the seat, the fuel tank
# and the wiring harness (the cell's access rules), so mend derives their removal and refitting.
name: engine_leak
category: part
failed: L_screw_upper_cover
agent: tech_L
part: engine
description: oil drips from the engine's crankcase gasket onto the skid plate
procedure: recovery_engine_leak
