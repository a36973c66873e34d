# The paper's case study: an engine leak seen while the upper cover is being fastened at station G.
name: engine_leak
category: part
failed: stationG_fasten_upper_cover
agent: G_r9
part: engine
description: >
  Oil is dripping from the engine gasket; seen by the station G camera after three of the four
  upper-cover fasteners were in.
procedure: recovery_engine_leak
