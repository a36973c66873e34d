now: 40
tasks:
  A_agv_transfer: {status: done, agent: agv, start: 0, end: 15}
  A_pick_frame: {status: done, agent: arm_A1, start: 15, end: 24}
  A_place_frame: {status: running, agent: arm_A1, start: 24}
  A_inspect_welds: {status: failed, agent: tech_A, start: 24, end: 38}
unavailable:
  - {agent: tech_A, from: 38}
  - {agent: arm_A1, from: 60, until: 90}
