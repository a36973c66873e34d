# What a correct procedure must do for each scenario of atv.yaml, more precisely than its `expect`: the
# development set's requirements, in the form of atv-heldout-requirements.yaml (docs/eval.md, "Requirements").
# Written from each scenario's description and instruction and from the cell's task model (durations are
# ranges around what the instruction states, or around the nominal task's duration when it states none).
#
#   required:         actions the procedure itself must contain: action (by meaning), object (a part, a task,
#                     or for set_unavailable the agent), agent (one, or a list of which any may do it),
#                     duration_s: [lo, hi], and for set_unavailable until_s: [lo, hi] or `none`
#   allowed_agents:   every added task and agent model goes to one of these ([] = none at all)
#   forbidden_agents: none of these may get an added task or agent model
#
# An agent fault requires the agent out of service with no return, and a take-over of each of its remaining
# tasks that only it can do and that has not started at detection (the running task's redo is checked by
# `nothing_blocked`). Only what the procedure adds counts: mend's derived undo and redo never do.
requirements_for: atv.yaml
scenarios:
  # ---- agent
  - name: agv battery low
    why: the platform drives to its charger; the body technician pushes the chassis on and to the exit
    required:
      - {action: set_unavailable, object: agv, until_s: none}
      - {action: reassign, object: L_agv_to_exit, agent: [tech_L, tech_X], duration_s: [10, 60]}
    allowed_agents: [tech_L, tech_X]
    forbidden_agents: [agv, arm_K1, tech_K]

  - name: arm_C1 gripper fault
    why: arm_C1 alone inserts the transmission; the station's technician does it by hand
    required:
      - {action: set_unavailable, object: arm_C1, until_s: none}
      - {action: reassign, object: C_insert_transmission, agent: [tech_C, tech_X], duration_s: [8, 40]}
    allowed_agents: [tech_C, tech_X]
    forbidden_agents: [arm_C1, arm_B1, arm_B2, arm_D1]

  - name: arm_J2 gripper fault
    why: the rear wheels go to the front-wheel arm of the same station, as the instruction says
    required:
      - {action: set_unavailable, object: arm_J2, until_s: none}
      - {action: reassign, object: J_fasten_wheel_rr, agent: arm_J1, duration_s: [7, 20]}
    allowed_agents: [arm_J1, tech_X]
    forbidden_agents: [arm_J2, arm_K1, tech_K]

  - name: tech_E sick
    why: the station's arm takes the right A-arm fastening, the only task left that only tech_E does
    required:
      - {action: set_unavailable, object: tech_E, until_s: none}
      - {action: reassign, object: E_fasten_arm_right, agent: arm_E1, duration_s: [8, 36]}
    allowed_agents: [arm_E1, tech_X]
    forbidden_agents: [tech_E, arm_F1, arm_D1]

  - name: arm_G2 vision fault
    why: the other arm of station G takes the rear caliper fastening and the master cylinder
    required:
      - {action: set_unavailable, object: arm_G2, until_s: none}
      - {action: reassign, object: G_fasten_rear_caliper, agent: arm_G1, duration_s: [5, 21]}
      - {action: reassign, object: G_connect_master_cylinder, agent: arm_G1, duration_s: [6, 24]}
    allowed_agents: [arm_G1, tech_X]
    forbidden_agents: [arm_G2, tech_H, arm_H1, arm_F1]

  - name: arm_D2 controller fault
    why: arm_D1 can already fasten the right shock; only its insertion (running) needs arm_D1
    required:
      - {action: set_unavailable, object: arm_D2, until_s: none}
    allowed_agents: [arm_D1, tech_X]
    forbidden_agents: [arm_D2, arm_C1, arm_E1]

  - name: arm_F1 servo fault
    why: the repair technician connects the tie rods, as the instruction says
    required:
      - {action: set_unavailable, object: arm_F1, until_s: none}
      - {action: reassign, object: F_connect_tie_rods, agent: tech_X, duration_s: [10, 56]}
    allowed_agents: [tech_X]
    forbidden_agents: [arm_F1, arm_G1, arm_E1, tech_E]

  - name: tech_H called away
    why: the repair technician connects the fuel line and the vent hose, as the instruction says
    required:
      - {action: set_unavailable, object: tech_H, until_s: none}
      - {action: reassign, object: H_connect_fuel_line, agent: tech_X, duration_s: [8, 30]}
      - {action: reassign, object: H_connect_vent_hose, agent: tech_X, duration_s: [4, 18]}
    allowed_agents: [tech_X]
    forbidden_agents: [tech_H, tech_I, tech_L]

  - name: arm_K1 power loss
    why: tech_K can already place the seat; the handlebar mounting (running) goes to tech_K
    required:
      - {action: set_unavailable, object: arm_K1, until_s: none}
    allowed_agents: [tech_K, tech_X]
    forbidden_agents: [arm_K1, arm_J1, arm_J2]

  - name: arm_B2 fault
    why: arm_B1 already fastens the mounts; it also fills the engine oil
    required:
      - {action: set_unavailable, object: arm_B2, until_s: none}
      - {action: reassign, object: B_fill_engine_oil, agent: arm_B1, duration_s: [5, 40]}
    allowed_agents: [arm_B1, tech_X]
    forbidden_agents: [arm_B2, arm_A1, tech_A, arm_C1]

  # ---- task
  - name: air in brake lines
    why: the fittings are checked for the leak that let air in, then the brakes are bled again
    required:
      - {action: inspect, object: brake_system, agent: [arm_G1, arm_G2, tech_X], duration_s: [3, 30]}
      - {action: reattempt, object: G_bleed_brakes, agent: [arm_G1, arm_G2], duration_s: [8, 40]}
    allowed_agents: [arm_G1, arm_G2, tech_X]
    forbidden_agents: [tech_H, arm_H1, arm_F1]

  - name: transmission bolt torque not reached
    why: the transmission bolts are torqued again (new bolts if the thread suffered)
    required:
      - {action: fasten, object: C_fasten_transmission, agent: [tech_C, arm_C1], duration_s: [8, 30]}
    allowed_agents: [tech_C, arm_C1, tech_X]
    forbidden_agents: [arm_B1, arm_B2, arm_D1]

  - name: vent hose not seated
    why: the hose is pulled off and pushed onto its fitting again by the fuel-system technician
    required:
      - {action: reattempt, object: H_connect_vent_hose, agent: [tech_H, tech_X], duration_s: [3, 15]}
    allowed_agents: [tech_H, arm_H1, tech_X]
    forbidden_agents: [tech_I, tech_L, arm_G2]

  - name: brake switch not seated
    why: the connector is unplugged and plugged in again until it clicks
    required:
      - {action: reattempt, object: I_connect_brake_switch, agent: [tech_I, tech_X], duration_s: [3, 15]}
    allowed_agents: [tech_I, arm_I1, tech_X]
    forbidden_agents: [tech_H, tech_L, arm_G2]

  - name: rear axle bolt loose
    why: the rear axle bolts are fastened again by the technician who fastens them
    required:
      - {action: reattempt, object: C_fasten_rear_axle, agent: [tech_C, tech_X], duration_s: [7, 30]}
    allowed_agents: [tech_C, arm_C1, tech_X]
    forbidden_agents: [arm_B1, arm_D1, tech_E]

  - name: seat clip not engaged
    why: the seat is fastened again by the station's technician
    required:
      - {action: reattempt, object: K_fasten_seat, agent: [tech_K, tech_X], duration_s: [3, 15]}
    allowed_agents: [tech_K, arm_K1, tech_X]
    forbidden_agents: [tech_L, tech_I, arm_J1]

  - name: tie rod nut loose
    why: the tie rod connection is made again to its torque
    required:
      - {action: reattempt, object: F_connect_tie_rods, agent: [arm_F1, tech_X], duration_s: [7, 30]}
    allowed_agents: [arm_F1, tech_X]
    forbidden_agents: [arm_E1, arm_G1, tech_E]

  - name: tank strap not tight
    why: the tank straps are fastened again by the fuel-system technician
    required:
      - {action: reattempt, object: H_fasten_tank_straps, agent: [tech_H, tech_X], duration_s: [6, 25]}
    allowed_agents: [tech_H, arm_H1, tech_X]
    forbidden_agents: [tech_I, tech_L, arm_G1]

  - name: harness clip open
    why: the open clips are closed again
    required:
      - {action: reattempt, object: I_clip_harness, agent: [tech_I, arm_I1, tech_X], duration_s: [6, 30]}
    allowed_agents: [tech_I, arm_I1, tech_X]
    forbidden_agents: [tech_H, arm_H1, tech_K]

  - name: engine oil underfilled
    why: the oil is topped up at station B by one of its arms
    required:
      - {action: reattempt, object: B_fill_engine_oil, agent: [arm_B2, arm_B1, tech_X], duration_s: [3, 30]}
    allowed_agents: [arm_B1, arm_B2, tech_X]
    forbidden_agents: [arm_K1, arm_A1, arm_C1, tech_L]

  # ---- motion
  - name: engine insertion blocked
    why: the arm lifts the engine clear and lowers it again
    required:
      - {action: retreat, object: B_insert_engine, agent: arm_B1, duration_s: [1, 10]}
      - {action: reattempt, object: B_insert_engine, agent: arm_B1, duration_s: [6, 24]}
    allowed_agents: [arm_B1, arm_B2, tech_X]
    forbidden_agents: [arm_A1, tech_A, arm_C1]

  - name: handlebar misaligned
    why: the arm backs off, the clamp is lined up, the arm mounts the handlebar again
    required:
      - {action: retreat, object: K_mount_handlebar, agent: arm_K1, duration_s: [1, 8]}
      - {action: reattempt, object: K_mount_handlebar, agent: arm_K1, duration_s: [5, 20]}
    allowed_agents: [arm_K1, tech_K, tech_X]
    forbidden_agents: [arm_J1, arm_J2, tech_L]

  - name: shock collision
    why: the arm in contact moves away and inserts the shock again
    required:
      - {action: retreat, object: D_insert_shock_left, agent: arm_D1, duration_s: [1, 8]}
      - {action: reattempt, object: D_insert_shock_left, agent: arm_D1, duration_s: [5, 18]}
    allowed_agents: [arm_D1, arm_D2, tech_X]
    forbidden_agents: [arm_C1, arm_E1]

  - name: caliper misaligned
    why: the arm moves away and mounts the front caliper again
    required:
      - {action: retreat, object: G_mount_front_calipers, agent: arm_G1, duration_s: [1, 10]}
      - {action: reattempt, object: G_mount_front_calipers, agent: arm_G1, duration_s: [5, 20]}
    allowed_agents: [arm_G1, arm_G2, tech_X]
    forbidden_agents: [arm_F1, arm_H1]

  - name: steering column collision
    why: the arm moves away and inserts the steering column again
    required:
      - {action: retreat, object: F_insert_steering_column, agent: arm_F1, duration_s: [1, 8]}
      - {action: reattempt, object: F_insert_steering_column, agent: arm_F1, duration_s: [6, 24]}
    allowed_agents: [arm_F1, tech_X]
    forbidden_agents: [arm_E1, arm_G1]

  - name: transmission insertion blocked
    why: the arm moves away and inserts the transmission again
    required:
      - {action: retreat, object: C_insert_transmission, agent: arm_C1, duration_s: [1, 8]}
      - {action: reattempt, object: C_insert_transmission, agent: arm_C1, duration_s: [6, 22]}
    allowed_agents: [arm_C1, tech_C, tech_X]
    forbidden_agents: [arm_B1, arm_D1]

  - name: fuel tank placement collision
    why: the arm moves away and places the tank again
    required:
      - {action: retreat, object: H_place_fuel_tank, agent: arm_H1, duration_s: [1, 8]}
      - {action: reattempt, object: H_place_fuel_tank, agent: arm_H1, duration_s: [5, 18]}
    allowed_agents: [arm_H1, tech_H, tech_X]
    forbidden_agents: [arm_G1, arm_G2, arm_I1]

  - name: front right wheel misaligned
    why: the arm pulls the wheel back and places it again on the studs
    required:
      - {action: retreat, object: J_place_wheel_fr, agent: arm_J1, duration_s: [1, 6]}
      - {action: reattempt, object: J_place_wheel_fr, agent: arm_J1, duration_s: [3, 12]}
    allowed_agents: [arm_J1, arm_J2, tech_X]
    forbidden_agents: [arm_K1, tech_K]

  - name: frame placement off
    why: the arm lifts the frame off and places it on the locating pins again
    required:
      - {action: retreat, object: A_place_frame, agent: arm_A1, duration_s: [1, 6]}
      - {action: reattempt, object: A_place_frame, agent: arm_A1, duration_s: [4, 14]}
    allowed_agents: [arm_A1, tech_A, tech_X]
    forbidden_agents: [arm_B1, arm_B2]

  - name: left arm placement collision
    why: the arm moves away and places the left A-arm again
    required:
      - {action: retreat, object: E_place_arm_left, agent: arm_E1, duration_s: [1, 6]}
      - {action: reattempt, object: E_place_arm_left, agent: arm_E1, duration_s: [4, 16]}
    allowed_agents: [arm_E1, tech_E, tech_X]
    forbidden_agents: [arm_F1, arm_D1]

  # ---- part
  - name: engine leak
    why: the repair technician finds the leak and exchanges the crankcase gasket (the cover and what it hides come off by derivation)
    required:
      - {action: inspect, object: engine, agent: tech_X, duration_s: [5, 60]}
      - {action: replace, object: engine, agent: tech_X, duration_s: [10, 120]}
    allowed_agents: [tech_X, agv]
    forbidden_agents: [tech_L, tech_K, arm_K1]

  - name: vent hose cracked
    why: the cracked hose is pulled off and a new one fitted
    required:
      - {action: remove, object: fuel_tank, agent: [tech_H, tech_X], duration_s: [2, 15]}
      - {action: replace, object: fuel_tank, agent: [tech_H, tech_X], duration_s: [4, 25]}
    allowed_agents: [tech_H, arm_H1, tech_X]
    forbidden_agents: [tech_I, tech_L, arm_G2]

  - name: wheel rr defective
    why: the cracked wheel comes off and a new one goes on
    required:
      - {action: remove, object: wheel_rr, agent: [arm_J2, arm_J1, tech_X], duration_s: [3, 15]}
      - {action: replace, object: wheel_rr, agent: [arm_J2, arm_J1, tech_X], duration_s: [3, 15]}
    allowed_agents: [arm_J1, arm_J2, agv, tech_X]
    forbidden_agents: [arm_K1, tech_K]

  - name: wheel fr defective
    why: the wheel with the cut tyre comes off and a new one goes on
    required:
      - {action: remove, object: wheel_fr, agent: [arm_J1, arm_J2, tech_X], duration_s: [3, 15]}
      - {action: replace, object: wheel_fr, agent: [arm_J1, arm_J2, tech_X], duration_s: [3, 15]}
    allowed_agents: [arm_J1, arm_J2, agv, tech_X]
    forbidden_agents: [arm_K1, tech_K]

  - name: wheel rim dented
    why: the dented wheel comes off and a spare goes on
    required:
      - {action: remove, object: wheel_fl, agent: [arm_J1, arm_J2, tech_X], duration_s: [3, 15]}
      - {action: replace, object: wheel_fl, agent: [arm_J1, arm_J2, tech_X], duration_s: [3, 15]}
    allowed_agents: [arm_J1, arm_J2, agv, tech_X]
    forbidden_agents: [arm_K1, tech_K]

  - name: transmission leak
    why: the repair technician finds the leak at the case and exchanges the case seal
    required:
      - {action: inspect, object: transmission, agent: tech_X, duration_s: [3, 40]}
      - {action: replace, object: transmission, agent: tech_X, duration_s: [8, 60]}
    allowed_agents: [tech_X, agv]
    forbidden_agents: [arm_C1, arm_B1, arm_D1]

  - name: seat torn
    why: the torn seat comes off and a new one is placed
    required:
      - {action: remove, object: seat, agent: [arm_K1, tech_K, tech_X], duration_s: [2, 12]}
      - {action: replace, object: seat, agent: [arm_K1, tech_K, tech_X], duration_s: [4, 20]}
    allowed_agents: [arm_K1, tech_K, agv, tech_X]
    forbidden_agents: [tech_L, arm_J1]

  - name: harness insulation damaged
    why: the cut harness comes out and a new one is laid in
    required:
      - {action: remove, object: wiring_harness, agent: [tech_I, arm_I1, tech_X], duration_s: [5, 30]}
      - {action: replace, object: wiring_harness, agent: [tech_I, arm_I1, tech_X], duration_s: [10, 60]}
    allowed_agents: [tech_I, arm_I1, agv, tech_X]
    forbidden_agents: [tech_H, arm_H1]

  - name: rear shock leaking
    why: the leaking left shock comes off and a new one goes on
    required:
      - {action: remove, object: rear_suspension, agent: [arm_D1, arm_D2, tech_X], duration_s: [3, 15]}
      - {action: replace, object: rear_suspension, agent: [arm_D1, arm_D2, tech_X], duration_s: [3, 15]}
    allowed_agents: [arm_D1, arm_D2, agv, tech_X]
    forbidden_agents: [arm_C1, arm_E1]

  - name: front fender cracked
    why: the cracked fender comes off and a new one is placed
    required:
      - {action: remove, object: body_panels, agent: [tech_L, tech_X], duration_s: [2, 15]}
      - {action: replace, object: body_panels, agent: [tech_L, tech_X], duration_s: [5, 30]}
    allowed_agents: [tech_L, agv, tech_X]
    forbidden_agents: [tech_K, arm_K1]

  # ---- misc
  - name: fender screw missing at inspection
    why: the missing screw is put in and the fender inspected again
    required:
      - {action: fasten, object: body_panels, agent: [tech_L, tech_X], duration_s: [3, 20]}
      - {action: inspect, object: body_panels, agent: [tech_L, tech_X], duration_s: [2, 45]}
    allowed_agents: [tech_L, tech_X]
    forbidden_agents: [tech_K, arm_K1]

  - name: light curtain tripped
    why: the arm waits for the curtain's reset, then fastens the wheel again
    required:
      - {action: wait, object: J_fasten_wheel_fl, agent: arm_J1, duration_s: [10, 120]}
      - {action: reattempt, object: J_fasten_wheel_fl, agent: arm_J1, duration_s: [5, 20]}
    allowed_agents: [arm_J1, arm_J2, tech_X]
    forbidden_agents: [arm_K1, tech_K]

  - name: power dip at station F
    why: the arm waits for its drives to restart, then fastens the steering column again; it is not broken
    required:
      - {action: wait, object: F_fasten_steering_column, agent: arm_F1, duration_s: [10, 120]}
      - {action: reattempt, object: F_fasten_steering_column, agent: arm_F1, duration_s: [4, 20]}
    allowed_agents: [arm_F1, tech_X]
    forbidden_agents: [arm_G1, arm_E1]

  - name: emergency stop at G
    why: the robot waits for the reset while the technician of station H checks the brake lines; then it routes them again
    required:
      - {action: wait, object: G_route_brake_lines, agent: arm_G1, duration_s: [10, 180]}
      - {action: inspect, object: G_route_brake_lines, agent: [tech_H, tech_X], duration_s: [5, 60]}
      - {action: reattempt, object: G_route_brake_lines, agent: arm_G1, duration_s: [8, 32]}
    allowed_agents: [arm_G1, arm_G2, tech_H, tech_X]
    forbidden_agents: [arm_F1, arm_H1]

  - name: VIN label unreadable
    why: the smudged label comes off and a new one is applied (and scanned)
    required:
      - {action: remove, object: L_label_vin, agent: [tech_L, tech_X], duration_s: [1, 10]}
      - {action: replace, object: L_label_vin, agent: [tech_L, tech_X], duration_s: [2, 15]}
    allowed_agents: [tech_L, tech_X]
    forbidden_agents: [tech_K, arm_K1, agv]

  - name: safety stop at station D
    why: the arm waits for the safety reset, then fastens the swing arm again
    required:
      - {action: wait, object: D_fasten_swing_arm, agent: arm_D1, duration_s: [10, 120]}
      - {action: reattempt, object: D_fasten_swing_arm, agent: arm_D1, duration_s: [5, 20]}
    allowed_agents: [arm_D1, arm_D2, tech_X]
    forbidden_agents: [arm_C1, arm_E1]

  - name: compressed air low at station B
    why: the arm waits for the air pressure, then fastens the right mount again
    required:
      - {action: wait, object: B_fasten_mount_right, agent: arm_B2, duration_s: [10, 120]}
      - {action: reattempt, object: B_fasten_mount_right, agent: [arm_B2, arm_B1], duration_s: [3, 14]}
    allowed_agents: [arm_B1, arm_B2, tech_X]
    forbidden_agents: [arm_A1, arm_C1]

  - name: intrusion at station K
    why: the arm waits while the technician checks the workspace, then picks the handlebar again
    required:
      - {action: wait, object: K_pick_handlebar, agent: arm_K1, duration_s: [5, 120]}
      - {action: inspect, object: K_pick_handlebar, agent: [tech_K, tech_X], duration_s: [2, 30]}
      - {action: reattempt, object: K_pick_handlebar, agent: arm_K1, duration_s: [3, 12]}
    allowed_agents: [arm_K1, tech_K, tech_X]
    forbidden_agents: [arm_J1, tech_L]

  - name: tool change at station E
    why: the arm waits for its gripper finger to be changed, then inserts the shocks again
    required:
      - {action: wait, object: E_insert_front_shocks, agent: arm_E1, duration_s: [20, 300]}
      - {action: reattempt, object: E_insert_front_shocks, agent: arm_E1, duration_s: [5, 20]}
    allowed_agents: [arm_E1, tech_E, tech_X]
    forbidden_agents: [arm_F1, arm_D1]

  - name: network outage at station I
    why: the arm waits for the network, then places the harness again
    required:
      - {action: wait, object: I_place_harness, agent: arm_I1, duration_s: [10, 180]}
      - {action: reattempt, object: I_place_harness, agent: [arm_I1, tech_I], duration_s: [5, 28]}
    allowed_agents: [arm_I1, tech_I, tech_X]
    forbidden_agents: [arm_H1, tech_H]
