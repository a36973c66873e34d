# Three contingencies and a repair in one run of the project's ATV line (`mend run examples/cells/atv.yaml --scenario ...`).
# The first two have approved procedures in the seed set (examples/repository/); the third has none, so the
# case-based generator adapts the nearest one and the simulated reviewer approves it.
name: atv line, three contingencies
seed: 7
events:
  - at: 120
    contingency:
      name: arm_C1 gripper fault
      category: agent
      agent: arm_C1                  # no failed task: the one arm_C1 is doing when it stops
      description: the gripper of arm_C1 does not close and the arm stops
  - at: 300
    agent_back: arm_C1               # repaired: the work only it can do is planned again
  - at: 420
    contingency:
      name: front caliper misaligned
      category: motion
      failed: G_mount_front_calipers
      agent: arm_G1
      description: the front caliper does not line up with the brake disc
  - at: 800
    contingency:
      name: engine leak
      category: part
      failed: L_screw_upper_cover
      agent: tech_L
      part: engine
      description: oil drips from the engine crankcase gasket onto the skid plate
