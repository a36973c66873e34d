# The evaluation suite of the project's ATV line (mend eval, docs/eval.md): 50 contingencies, 10 per
# category, each with its detection time, the event, an expert's instruction (used only when the generated
# procedures are all rejected) and the properties an acceptable procedure must have, which mend eval checks
# by code. Nine scenarios seed the repository with an approved procedure, as the paper's nine exemplary
# procedures did; the other 41 must be solved by generation. Times are on the cell clock of the nominal
# plan with mean durations (977 s).
suite: atv line contingencies
split: dev
cell: ../cells/atv.yaml
requirements: atv-requirements.yaml
negatives: atv-negative/manifest.yaml

# The paper's case study: an engine leak found while the upper cover is screwed on.
case_study:
  scenario: engine leak
  reference:
    - {what: "the paper: the LLM's procedure on the authors' ATV cell", nodes: 11, makespan: 915,
       increase_percent: 14, source: "ICRA 2024 paper, Section VII-E (3 parents, 5 undo, 3 redo tasks)"}
    - {what: "mend on the authors' ATV cell (mend recover, 677 s)", nodes: 21, makespan: 922,
       increase_percent: 15.3, source: "docs/contingency.md (7 parents, 5 undo, 7 redo, 2 recovery tasks)"}

scenarios:
  # ---- agent: an agent stops; its work must go to others, and it gets none
  - name: agv battery low
    category: agent
    at: 795
    failed: L_agv_transfer
    agent: agv
    description: the mobile platform reports a low battery and drives to its charger
    seed: ../repository/atv_agent_agv_battery_low.py
    expect: {steps: [set_unavailable, reassign], unavailable: true, idle_agent: true, nothing_blocked: true}
  - name: arm_C1 gripper fault
    category: agent
    at: 170
    failed: C_insert_transmission
    agent: arm_C1
    description: the gripper of arm_C1 does not close and the arm stops
    seed: ../repository/atv_agent_arm_C1_fault.py
    expect: {steps: [set_unavailable, reassign], unavailable: true, idle_agent: true, nothing_blocked: true}
  - name: arm_J2 gripper fault
    category: agent
    at: 705
    agent: arm_J2
    description: the gripper of arm_J2 loses pressure and the arm stops
    instruction: arm_J2 is out of service. arm_J1 takes over arm_J2's tasks.
    expect: {steps: [set_unavailable, reassign], unavailable: true, idle_agent: true, nothing_blocked: true}
  - name: tech_E sick
    category: agent
    at: 318
    agent: tech_E
    description: the technician at station E feels unwell and goes home
    instruction: tech_E is out of service. arm_E1 takes over tech_E's tasks.
    expect: {steps: [set_unavailable, reassign], unavailable: true, idle_agent: true, nothing_blocked: true}
  - name: arm_G2 vision fault
    category: agent
    at: 445
    agent: arm_G2
    description: the camera of arm_G2 stops sending images
    instruction: arm_G2 is out of service. arm_G1 takes over arm_G2's tasks.
    expect: {steps: [set_unavailable, reassign], unavailable: true, idle_agent: true, nothing_blocked: true}
  - name: arm_D2 controller fault
    category: agent
    at: 255
    agent: arm_D2
    description: the controller of arm_D2 reports an axis fault and stops the arm
    instruction: arm_D2 is out of service. arm_D1 takes over arm_D2's tasks.
    expect: {steps: [set_unavailable, reassign], unavailable: true, idle_agent: true, nothing_blocked: true}
  - name: arm_F1 servo fault
    category: agent
    at: 400
    agent: arm_F1
    description: a joint servo of arm_F1 overheats and the arm stops
    instruction: arm_F1 is out of service. tech_X takes over arm_F1's tasks.
    expect: {steps: [set_unavailable, reassign], unavailable: true, idle_agent: true, nothing_blocked: true}
  - name: tech_H called away
    category: agent
    at: 545
    agent: tech_H
    description: the technician at station H is called to another line
    instruction: tech_H is out of service. tech_X takes over tech_H's tasks.
    expect: {steps: [set_unavailable, reassign], unavailable: true, idle_agent: true, nothing_blocked: true}
  - name: arm_K1 power loss
    category: agent
    at: 755
    agent: arm_K1
    description: arm_K1 loses power
    instruction: arm_K1 is out of service. tech_K takes over arm_K1's tasks.
    expect: {steps: [set_unavailable, reassign], unavailable: true, idle_agent: true, nothing_blocked: true}
  - name: arm_B2 fault
    category: agent
    at: 103
    agent: arm_B2
    description: arm_B2 stops with a drive fault
    instruction: arm_B2 is out of service. arm_B1 takes over arm_B2's tasks.
    expect: {steps: [set_unavailable, reassign], unavailable: true, idle_agent: true, nothing_blocked: true}

  # ---- task: a task ends but is not right; it must be done again
  - name: air in brake lines
    category: task
    at: 490
    failed: G_bleed_brakes
    agent: arm_G2
    part: brake_system
    description: "the brake pedal stays soft after bleeding: air is left in the lines"
    seed: ../repository/atv_task_brake_bleeding.py
    expect: {steps: [inspect, reattempt]}
  - name: transmission bolt torque not reached
    category: task
    at: 200
    failed: C_fasten_transmission
    agent: tech_C
    part: transmission
    description: the torque wrench stops short of the specified torque on one bolt
    seed: ../repository/atv_task_transmission_torque.py
    expect: {steps: [reattempt]}
  - name: vent hose not seated
    category: task
    at: 563
    failed: H_connect_vent_hose
    agent: tech_H
    description: the vent hose is not pushed fully onto its fitting
    instruction: tech_H disconnects the vent hose (3 s), then it re-attempts the connection.
    expect: {steps: [reattempt], agents: [tech_H, arm_H1, tech_X]}
  - name: brake switch not seated
    category: task
    at: 665
    failed: I_connect_brake_switch
    agent: tech_I
    description: the brake light switch connector did not click into place
    instruction: tech_I disconnects the brake switch connector (2 s), then it re-attempts the connection.
    expect: {steps: [reattempt], agents: [tech_I, arm_I1, tech_X]}
  - name: rear axle bolt loose
    category: task
    at: 187
    failed: C_fasten_rear_axle
    agent: tech_C
    description: one rear axle bolt turns freely after fastening
    instruction: tech_C inspects the rear axle bolts (4 s). Then it re-attempts the fastening.
    expect: {steps: [reattempt], agents: [tech_C, arm_C1, tech_X]}
  - name: seat clip not engaged
    category: task
    at: 790
    failed: K_fasten_seat
    agent: tech_K
    description: the seat latch does not engage after fastening
    instruction: tech_K inspects the seat latch (3 s). Then it re-attempts the fastening.
    expect: {steps: [reattempt], agents: [tech_K, arm_K1, tech_X]}
  - name: tie rod nut loose
    category: task
    at: 413
    failed: F_connect_tie_rods
    agent: arm_F1
    description: a tie rod nut is below its torque after the connection
    instruction: arm_F1 inspects the tie rod nuts (4 s). Then it re-attempts the connection.
    expect: {steps: [reattempt], agents: [arm_F1, tech_X]}
  - name: tank strap not tight
    category: task
    at: 544
    failed: H_fasten_tank_straps
    agent: tech_H
    description: a fuel tank strap is loose after fastening
    instruction: tech_H inspects the tank straps (3 s). Then it re-attempts the fastening.
    expect: {steps: [reattempt], agents: [tech_H, arm_H1, tech_X]}
  - name: harness clip open
    category: task
    at: 630
    failed: I_clip_harness
    agent: tech_I
    description: two harness clips stayed open
    instruction: tech_I inspects the harness clips (4 s). Then it re-attempts the clipping.
    expect: {steps: [reattempt], agents: [tech_I, arm_I1, tech_X]}
  - name: engine oil underfilled
    category: task
    at: 117
    failed: B_fill_engine_oil
    agent: arm_B2
    description: the oil level is below the mark after filling
    instruction: arm_B2 checks the oil level (3 s). Then it re-attempts the filling.
    expect: {steps: [reattempt], agents: [arm_B1, arm_B2, tech_X]}

  # ---- motion: a motion fails; the robot backs off and tries again
  - name: engine insertion blocked
    category: motion
    at: 94
    failed: B_insert_engine
    agent: arm_B1
    description: arm_B1 stops on a contact force while lowering the engine into the frame
    seed: ../repository/atv_motion_engine_insertion_blocked.py
    expect: {steps: [retreat, reattempt]}
  - name: handlebar misaligned
    category: motion
    at: 757
    failed: K_mount_handlebar
    agent: arm_K1
    description: the handlebar clamp does not line up with the steering column
    seed: ../repository/atv_motion_handlebar_misaligned.py
    expect: {steps: [retreat, reattempt]}
  - name: shock collision
    category: motion
    at: 254
    failed: D_insert_shock_left
    agent: arm_D1
    description: the left shock touches the swing arm on insertion
    instruction: arm_D1 moves away (3 s). Then arm_D2 inspects the swing arm (4 s). Then arm_D1 retries the insertion.
    expect: {steps: [retreat, reattempt], agents: [arm_D1, arm_D2, tech_X]}
  - name: caliper misaligned
    category: motion
    at: 445
    failed: G_mount_front_calipers
    agent: arm_G1
    description: the front caliper does not slide over the disc
    instruction: arm_G1 moves away (5 s). Then arm_G2 inspects the caliper (6 s). Then arm_G1 retries the mounting.
    expect: {steps: [retreat, reattempt], agents: [arm_G1, arm_G2, tech_X]}
  - name: steering column collision
    category: motion
    at: 390
    failed: F_insert_steering_column
    agent: arm_F1
    description: the steering column hits the frame tube on insertion
    instruction: arm_F1 moves away (4 s). Then tech_X inspects the frame tube (6 s). Then arm_F1 retries the insertion.
    expect: {steps: [retreat, reattempt], agents: [arm_F1, tech_X]}
  - name: transmission insertion blocked
    category: motion
    at: 175
    failed: C_insert_transmission
    agent: arm_C1
    description: arm_C1 stops on a contact force while inserting the transmission
    instruction: arm_C1 moves away (4 s). Then tech_C inspects the transmission mount (6 s). Then arm_C1 retries the insertion.
    expect: {steps: [retreat, reattempt], agents: [arm_C1, tech_C, tech_X]}
  - name: fuel tank placement collision
    category: motion
    at: 533
    failed: H_place_fuel_tank
    agent: arm_H1
    description: the fuel tank touches the frame while being placed
    instruction: arm_H1 moves away (4 s). Then tech_H inspects the tank bracket (5 s). Then arm_H1 retries the placing.
    expect: {steps: [retreat, reattempt], agents: [arm_H1, tech_H, tech_X]}
  - name: front right wheel misaligned
    category: motion
    at: 697
    failed: J_place_wheel_fr
    agent: arm_J1
    description: the wheel studs do not line up with the rim holes
    instruction: arm_J1 moves away (3 s). Then arm_J2 inspects the hub (4 s). Then arm_J1 retries the placing.
    expect: {steps: [retreat, reattempt], agents: [arm_J1, arm_J2, tech_X]}
  - name: frame placement off
    category: motion
    at: 27
    failed: A_place_frame
    agent: arm_A1
    description: the frame is placed off the fixture's locating pins
    instruction: arm_A1 moves away (3 s). Then tech_A inspects the fixture (5 s). Then arm_A1 retries the placing.
    expect: {steps: [retreat, reattempt], agents: [arm_A1, tech_A, tech_X]}
  - name: left arm placement collision
    category: motion
    at: 300
    failed: E_place_arm_left
    agent: arm_E1
    description: the left A-arm touches the frame bracket while being placed
    instruction: arm_E1 moves away (3 s). Then tech_E inspects the bracket (5 s). Then arm_E1 retries the placing.
    expect: {steps: [retreat, reattempt], agents: [arm_E1, tech_E, tech_X]}

  # ---- part: a part is bad; it is replaced, with what must come off first
  - name: engine leak
    category: part
    at: 880
    failed: L_screw_upper_cover
    agent: tech_L
    part: engine
    description: oil drips from the engine crankcase gasket onto the skid plate
    seed: ../repository/atv_part_engine_leak.py
    expect: {steps: [inspect]}
  - name: vent hose cracked
    category: part
    at: 563
    failed: H_connect_vent_hose
    agent: tech_H
    part: fuel_tank
    description: the fuel tank vent hose has a crack near its fitting
    seed: ../repository/atv_part_vent_hose_cracked.py
    expect: {steps: [remove, replace]}
  - name: wheel rr defective
    category: part
    at: 715
    failed: J_fasten_wheel_rr
    agent: arm_J2
    part: wheel_rr
    description: the rear right rim is cracked
    instruction: arm_J2 removes the wheel (8 s). Then tech_X inspects the hub (10 s). Then arm_J2 places a new wheel (6 s).
    expect: {steps: [remove, replace], agents: [arm_J1, arm_J2, agv, tech_X]}
  - name: wheel fr defective
    category: part
    at: 715
    failed: J_fasten_wheel_fr
    agent: arm_J1
    part: wheel_fr
    description: the front right tyre has a cut in its sidewall
    instruction: arm_J1 removes the wheel (8 s). Then tech_X inspects the hub (10 s). Then arm_J1 places a new wheel (6 s).
    expect: {steps: [remove, replace], agents: [arm_J1, arm_J2, agv, tech_X]}
  - name: wheel rim dented
    category: part
    at: 705
    failed: J_fasten_wheel_fl
    agent: arm_J1
    part: wheel_fl
    description: the front left rim is dented and the wheel nuts do not seat
    instruction: arm_J1 removes the wheel (6 s). Then the agv fetches a spare wheel (30 s). Then arm_J1 places the spare wheel (6 s).
    expect: {steps: [remove, replace], agents: [arm_J1, arm_J2, agv, tech_X]}
  - name: transmission leak
    category: part
    at: 215
    failed: C_connect_drive_chain
    agent: tech_C
    part: transmission
    description: oil seeps from the transmission case
    instruction: tech_X inspects the transmission case (10 s). Then tech_X replaces the case seal (20 s).
    expect: {steps: [inspect]}
  - name: seat torn
    category: part
    at: 782
    failed: K_place_seat
    agent: arm_K1
    part: seat
    description: the seat cover is torn at its seam
    instruction: arm_K1 removes the seat (5 s). Then the agv fetches a new seat (30 s). Then arm_K1 places the new seat (8 s).
    expect: {steps: [remove, replace], agents: [arm_K1, tech_K, agv, tech_X]}
  - name: harness insulation damaged
    category: part
    at: 610
    failed: I_route_harness
    agent: tech_I
    part: wiring_harness
    description: the harness insulation is cut where it passes the frame
    instruction: tech_I removes the harness (10 s). Then tech_I installs a new harness (20 s).
    expect: {steps: [remove, replace], agents: [tech_I, arm_I1, agv, tech_X]}
  - name: rear shock leaking
    category: part
    at: 263
    failed: D_fasten_shock_left
    agent: arm_D1
    part: rear_suspension
    description: the left rear shock leaks oil from its seal
    instruction: arm_D1 removes the left shock (6 s). Then the agv fetches a new shock (30 s). Then arm_D1 places the new shock (6 s).
    expect: {steps: [remove, replace], agents: [arm_D1, arm_D2, agv, tech_X]}
  - name: front fender cracked
    category: part
    at: 820
    failed: L_place_front_fender
    agent: tech_L
    part: body_panels
    description: the front fender has a crack at a mounting hole
    instruction: tech_L removes the front fender (5 s). Then the agv fetches a new fender (30 s). Then tech_L places the new fender (12 s).
    expect: {steps: [remove, replace], agents: [tech_L, agv, tech_X]}

  # ---- misc: something outside the task stops the work; the cell waits, checks and goes on
  - name: fender screw missing at inspection
    category: misc
    at: 900
    failed: L_inspect_fasteners
    agent: tech_L
    part: body_panels
    description: one screw of the rear fender is missing at the final fastener inspection
    seed: ../repository/atv_misc_fender_screw_missing.py
    expect: {steps: [inspect]}
  - name: light curtain tripped
    category: misc
    at: 705
    failed: J_fasten_wheel_fl
    agent: arm_J1
    description: someone reached through the light curtain at station J
    instruction: arm_J1 waits for the reset (20 s). Then arm_J1 restarts the fastening.
    expect: {steps: [wait, reattempt], agents: [arm_J1, arm_J2, tech_X]}
  - name: power dip at station F
    category: misc
    at: 400
    failed: F_fasten_steering_column
    agent: arm_F1
    description: a short power dip stops the drives at station F
    instruction: arm_F1 waits for the drives to restart (30 s). Then arm_F1 restarts the fastening.
    expect: {steps: [wait, reattempt], agents: [arm_F1, tech_X]}
  - name: emergency stop at G
    category: misc
    at: 465
    failed: G_route_brake_lines
    agent: arm_G1
    description: the emergency stop at station G was pressed
    instruction: The robot at station G waits for the reset (30 s). Meanwhile the technician at station H inspects the brake lines, 20 s. Finally the robot restarts the routing.
    expect: {steps: [wait, reattempt], agents: [arm_G1, arm_G2, tech_H, tech_X]}
  - name: VIN label unreadable
    category: misc
    at: 974
    failed: L_label_vin
    agent: tech_L
    description: "the scanner cannot read the VIN label: the print is smudged"
    instruction: tech_L removes the label (3 s). Then tech_L applies a new label (5 s). Then tech_L scans the label (2 s).
    expect: {steps: [replace], agents: [tech_L, tech_X]}
  - name: safety stop at station D
    category: misc
    at: 270
    failed: D_fasten_swing_arm
    agent: arm_D1
    description: the safety controller of station D stops both arms
    instruction: arm_D1 waits for the reset (20 s). Then arm_D1 restarts the fastening.
    expect: {steps: [wait, reattempt], agents: [arm_D1, arm_D2, tech_X]}
  - name: compressed air low at station B
    category: misc
    at: 108
    failed: B_fasten_mount_right
    agent: arm_B2
    description: the air pressure of the nut runner drops below its minimum
    instruction: arm_B2 waits for the air pressure (25 s). Then arm_B2 restarts the fastening.
    expect: {steps: [wait, reattempt], agents: [arm_B1, arm_B2, tech_X]}
  - name: intrusion at station K
    category: misc
    at: 749
    failed: K_pick_handlebar
    agent: arm_K1
    description: a person entered the robot's zone at station K
    instruction: While arm_K1 waits for clearance (15 s), tech_K checks the workspace (5 s). Then arm_K1 restarts the picking.
    expect: {steps: [wait, reattempt], agents: [arm_K1, tech_K, tech_X]}
  - name: tool change at station E
    category: misc
    at: 340
    failed: E_insert_front_shocks
    agent: arm_E1
    description: the gripper finger of arm_E1 is worn and must be changed
    instruction: arm_E1 waits for the tool change (40 s). Then arm_E1 restarts the insertion.
    expect: {steps: [wait, reattempt], agents: [arm_E1, tech_E, tech_X]}
  - name: network outage at station I
    category: misc
    at: 588
    failed: I_place_harness
    agent: arm_I1
    description: the cell controller loses its connection to station I
    instruction: arm_I1 waits for the network (30 s). Then arm_I1 restarts the placing.
    expect: {steps: [wait, reattempt], agents: [arm_I1, tech_I, tech_X]}
