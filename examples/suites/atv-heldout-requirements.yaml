# What a correct procedure must do for each scenario of atv-heldout.yaml, more precisely than its `expect`.
# Written with the suite, before the generators were changed; it is the reference for a stronger judge.
#
# Shape (per scenario, matched by `name`):
#   why:              one line: the reason the required actions are the right answer
#   required:         actions the procedure itself must contain, in order of execution. Each is
#                       action:     what is done, by meaning (a judge maps the verb of an added task to it):
#                                   set_unavailable, reassign (an add_agent_model), retreat (move away,
#                                   retract, withdraw, back off), home (go to the home position), reattempt
#                                   (do the failed or named task again), wait, inspect, remove, replace
#                                   (fit, install, exchange), repair (weld, tap a thread, free), finish
#                                   (grind), fasten (tighten, torque), connect, fill, adjust (set a tool,
#                                   align a part, open a clamp), clean, fetch, move_aside, enter_data, discard
#                       object:     what it acts on: a part id of the cell (wheel_rl), a task id
#                                   (C_insert_rear_axle), or for set_unavailable the agent id
#                       agent:      who must do it (the added task's agent, or the agent a reassign adds);
#                                   a list means any one of them
#                       duration_s: [lo, hi] plausible seconds for the action (for reassign: the added model)
#                       until_s:    (set_unavailable only) [lo, hi] on the cell clock for the return time;
#                                   `none` means no return time may be given
#   allowed_agents:   every added task and every added agent model goes to one of these ([] = none at all)
#   forbidden_agents: none of these may get an added task or agent model (listed for a judge's negative checks;
#                     the agents of other stations that a careless copy would pick are named)
#
# A required action is met only by what the procedure adds: the redo copies mend derives for the failed task
# and the undone work never count as a required action (otherwise a procedure that does nothing would pass).
# Durations are ranges around what the instruction states (loose wording widens them); a duration far below a
# range (0.1 s for a fuel top-up) is wrong even when the procedure applies cleanly.
requirements_for: atv-heldout.yaml
scenarios:
  # ---- agent
  - name: arm_H1 safety circuit fault
    why: the fuel-tank arm is broken and is the only agent that places the tank, so the station's human must place it
    required:
      - {action: set_unavailable, object: arm_H1, until_s: none}
      - {action: reassign, object: H_place_fuel_tank, agent: tech_H, duration_s: [9, 25]}
    allowed_agents: [tech_H, tech_X]
    forbidden_agents: [arm_H1, arm_G1, arm_G2, arm_I1, tech_I, agv]

  - name: tech_K at first aid
    why: tech_K is the only agent for the levers, the handlebar clamp and the seat fastening; he returns in about ten minutes
    required:
      - {action: set_unavailable, object: tech_K, until_s: [1000, 1700]}
      - {action: reassign, object: K_attach_brake_levers, agent: tech_X, duration_s: [9, 20]}
      - {action: reassign, object: K_fasten_handlebar, agent: tech_X, duration_s: [10, 20]}
      - {action: reassign, object: K_fasten_seat, agent: arm_K1, duration_s: [5, 15]}
    allowed_agents: [tech_X, arm_K1]
    forbidden_agents: [tech_K, tech_L, tech_I, arm_J1]

  - name: arm_E1 encoder lost
    why: arm_E1 alone places both A-arms and inserts the front shocks; the station's technician takes these three
    required:
      - {action: set_unavailable, object: arm_E1, until_s: none}
      - {action: reassign, object: E_place_arm_left, agent: tech_E, duration_s: [8, 16]}
      - {action: reassign, object: E_place_arm_right, agent: tech_E, duration_s: [8, 16]}
      - {action: reassign, object: E_insert_front_shocks, agent: tech_E, duration_s: [10, 22]}
    allowed_agents: [tech_E, tech_X]
    forbidden_agents: [arm_E1, arm_F1, arm_D1, arm_D2]

  - name: tech_L wrist strain
    why: every remaining task of station L is tech_L's alone; the roaming technician does them all, tech_L gets none
    required:
      - {action: set_unavailable, object: tech_L, until_s: none}
      - {action: reassign, object: L_place_rear_fender, agent: tech_X, duration_s: [10, 20]}
      - {action: reassign, object: L_screw_front_fender, agent: tech_X, duration_s: [8, 16]}
      - {action: reassign, object: L_screw_rear_fender, agent: tech_X, duration_s: [8, 16]}
      - {action: reassign, object: L_place_upper_cover, agent: tech_X, duration_s: [10, 20]}
      - {action: reassign, object: L_screw_upper_cover, agent: tech_X, duration_s: [10, 24]}
      - {action: reassign, object: L_inspect_fasteners, agent: tech_X, duration_s: [30, 55]}
      - {action: reassign, object: L_fill_fuel, agent: tech_X, duration_s: [18, 35]}
      - {action: reassign, object: L_test_lights, agent: tech_X, duration_s: [6, 12]}
      - {action: reassign, object: L_test_brakes, agent: tech_X, duration_s: [8, 14]}
      - {action: reassign, object: L_label_vin, agent: tech_X, duration_s: [3, 8]}
    allowed_agents: [tech_X]
    forbidden_agents: [tech_L, tech_K, arm_K1, agv]

  - name: arm_J1 transducer fault
    why: arm_J1 alone does the front wheels; the rear-wheel arm of the same station takes them (it already can run the torque check)
    required:
      - {action: set_unavailable, object: arm_J1, until_s: none}
      - {action: reassign, object: J_place_wheel_fr, agent: arm_J2, duration_s: [5, 9]}
      - {action: reassign, object: J_fasten_wheel_fl, agent: arm_J2, duration_s: [8, 14]}
      - {action: reassign, object: J_fasten_wheel_fr, agent: arm_J2, duration_s: [8, 14]}
    allowed_agents: [arm_J2]
    forbidden_agents: [arm_J1, arm_K1, tech_K, tech_I]

  - name: tech_C called to the office
    why: tech_C returns in about five minutes; the axle bolts go to the station's arm and the drive chain to the repair technician
    required:
      - {action: set_unavailable, object: tech_C, until_s: [360, 700]}
      - {action: reassign, object: C_fasten_rear_axle, agent: arm_C1, duration_s: [12, 20]}
      - {action: reassign, object: C_connect_drive_chain, agent: tech_X, duration_s: [15, 28]}
    allowed_agents: [arm_C1, tech_X]
    forbidden_agents: [tech_C, tech_E, arm_D1, arm_B2]

  - name: agv scanner dirty
    why: only the platform carries the chassis; it is away for about fifteen minutes and nobody takes its trips
    required:
      - {action: set_unavailable, object: agv, until_s: [1200, 1900]}
    allowed_agents: []
    forbidden_agents: [agv, tech_I, tech_X, tech_K, arm_J1, arm_J2]

  # ---- task
  - name: front left nuts under torque
    why: the front left wheel's nuts must be torqued again by the arm that fastens that wheel before the check is repeated
    required:
      - {action: fasten, object: wheel_fl, agent: arm_J1, duration_s: [8, 14]}
    allowed_agents: [arm_J1, arm_J2, tech_X]
    forbidden_agents: [tech_K, tech_L, agv, arm_K1]

  - name: front shock bolt spinning
    why: the shock bolt must be tightened again with the nut held, by the station's technician
    required:
      - {action: fasten, object: front_suspension, agent: tech_E, duration_s: [12, 30]}
    allowed_agents: [tech_E, arm_E1, tech_X]
    forbidden_agents: [arm_F1, tech_H, tech_C]

  - name: handlebar clamp under torque
    why: the wrench setting is corrected first, then the clamp bolts are torqued again; both by the person with the wrench
    required:
      - {action: adjust, object: K_fasten_handlebar, agent: tech_K, duration_s: [2, 15]}
      - {action: fasten, object: handlebar, agent: tech_K, duration_s: [8, 18]}
    allowed_agents: [tech_K, tech_X]
    forbidden_agents: [arm_K1, tech_L, arm_J1]

  - name: ignition and starter plugs swapped
    why: the ignition lead comes off the wrong socket and goes onto the right one; the starter follows normally
    required:
      - {action: remove, object: I_connect_ignition, agent: tech_I, duration_s: [1, 8]}
      - {action: connect, object: I_connect_ignition, agent: tech_I, duration_s: [5, 14]}
    allowed_agents: [tech_I, tech_X]
    forbidden_agents: [arm_I1, tech_H, tech_L]

  - name: fuel tank only half full
    why: the tank is topped up to the mark by the technician who fills it
    required:
      - {action: fill, object: fuel_tank, agent: tech_L, duration_s: [8, 25]}
    allowed_agents: [tech_L, tech_X]
    forbidden_agents: [agv, tech_H, arm_H1]

  - name: engine mount bolt cross-threaded
    why: the bad bolt comes out, the thread is chased by a human, and a new bolt is run in by the station's arm
    required:
      - {action: remove, object: B_fasten_mount_left, agent: arm_B2, duration_s: [2, 8]}
      - {action: repair, object: engine, agent: tech_X, duration_s: [15, 60]}
      - {action: fasten, object: B_fasten_mount_left, agent: [arm_B2, arm_B1], duration_s: [4, 10]}
    allowed_agents: [arm_B2, arm_B1, tech_X]
    forbidden_agents: [tech_A, tech_C, arm_C1]

  - name: frame clamp half closed
    why: the clamp is opened and closed again by the frame arm; nothing else is touched
    required:
      - {action: adjust, object: A_clamp_frame, agent: arm_A1, duration_s: [1, 4]}
      - {action: reattempt, object: A_clamp_frame, agent: arm_A1, duration_s: [3, 7]}
    allowed_agents: [arm_A1, tech_A, tech_X]
    forbidden_agents: [arm_B1, arm_B2]

  # ---- motion
  - name: rear axle sprocket catches
    why: the arm backs the axle out along its line and inserts it again slowly
    required:
      - {action: retreat, object: C_insert_rear_axle, agent: arm_C1, duration_s: [1, 6]}
      - {action: reattempt, object: C_insert_rear_axle, agent: arm_C1, duration_s: [10, 20]}
    allowed_agents: [arm_C1, tech_C, tech_X]
    forbidden_agents: [arm_D1, arm_B1, arm_D2]

  - name: front shock eye misses bracket
    why: the arm backs off, the technician aligns the shock eye, the arm inserts again
    required:
      - {action: retreat, object: E_insert_front_shocks, agent: arm_E1, duration_s: [2, 7]}
      - {action: adjust, object: front_suspension, agent: tech_E, duration_s: [3, 12]}
      - {action: reattempt, object: E_insert_front_shocks, agent: arm_E1, duration_s: [8, 15]}
    allowed_agents: [arm_E1, tech_E, tech_X]
    forbidden_agents: [arm_F1, arm_D1]

  - name: rear left wheel tilted on hub
    why: the wheel is pulled back off the studs, the arm re-homes, then places the wheel again
    required:
      - {action: retreat, object: J_place_wheel_rl, agent: arm_J2, duration_s: [1, 6]}
      - {action: home, object: J_place_wheel_rl, agent: arm_J2, duration_s: [3, 8]}
      - {action: reattempt, object: J_place_wheel_rl, agent: arm_J2, duration_s: [5, 10]}
    allowed_agents: [arm_J2, arm_J1, tech_X]
    forbidden_agents: [arm_K1, tech_K]

  - name: harness snagged on frame edge
    why: the arm is moved clear, the technician frees the connector and lays the harness in by hand
    required:
      - {action: retreat, object: I_place_harness, agent: arm_I1, duration_s: [1, 6]}
      - {action: repair, object: wiring_harness, agent: tech_I, duration_s: [5, 20]}
      - {action: reattempt, object: I_place_harness, agent: tech_I, duration_s: [10, 20]}
    allowed_agents: [arm_I1, tech_I, tech_X]
    forbidden_agents: [arm_H1, tech_H]

  - name: fuel tank slipped in gripper
    why: the arm sets the tank back on the rack and picks it again with the gripper centred
    required:
      - {action: retreat, object: H_pick_fuel_tank, agent: arm_H1, duration_s: [3, 8]}
      - {action: reattempt, object: H_pick_fuel_tank, agent: arm_H1, duration_s: [5, 10]}
    allowed_agents: [arm_H1, tech_H, tech_X]
    forbidden_agents: [arm_G1, arm_G2, arm_I1]

  - name: engine pick off target
    why: a human puts the pallet back on its stop while the arm homes; the arm then picks the engine again
    required:
      - {action: adjust, object: engine, agent: tech_X, duration_s: [8, 30]}
      - {action: home, object: B_pick_engine, agent: arm_B1, duration_s: [5, 15]}
      - {action: reattempt, object: B_pick_engine, agent: arm_B1, duration_s: [6, 12]}
    allowed_agents: [arm_B1, arm_B2, tech_X]
    forbidden_agents: [arm_A1, tech_A, arm_C1]

  - name: rear caliper hits the disc
    why: the arm withdraws, lets the disc settle for a moment, and mounts the caliper again on a slower path
    required:
      - {action: retreat, object: G_mount_rear_caliper, agent: arm_G2, duration_s: [1, 6]}
      - {action: wait, object: G_mount_rear_caliper, agent: arm_G2, duration_s: [0.5, 3]}
      - {action: reattempt, object: G_mount_rear_caliper, agent: arm_G2, duration_s: [8, 15]}
    allowed_agents: [arm_G2, arm_G1, tech_X]
    forbidden_agents: [arm_F1, arm_H1]

  # ---- part
  - name: handlebar bent
    why: a bent handlebar is exchanged, not straightened; the repair technician removes it and fits a new one
    required:
      - {action: remove, object: handlebar, agent: tech_X, duration_s: [5, 15]}
      - {action: replace, object: handlebar, agent: tech_X, duration_s: [8, 20]}
    allowed_agents: [tech_X, tech_K, arm_K1, agv]
    forbidden_agents: [tech_L, arm_J1, arm_F1]

  - name: master cylinder cracked
    why: the cracked master cylinder is taken out and a new one installed; the brake arm connects it again (derived redo)
    required:
      - {action: remove, object: brake_system, agent: tech_X, duration_s: [12, 35]}
      - {action: replace, object: brake_system, agent: tech_X, duration_s: [20, 45]}
    allowed_agents: [tech_X, arm_G1, arm_G2, agv]
    forbidden_agents: [tech_H, arm_H1, arm_F1]

  - name: rear left tyre soft
    why: the wheel with the leaking valve comes off and a new wheel goes on; it is fastened again (derived redo)
    required:
      - {action: remove, object: wheel_rl, agent: arm_J2, duration_s: [4, 9]}
      - {action: replace, object: wheel_rl, agent: arm_J2, duration_s: [4, 9]}
    allowed_agents: [arm_J2, arm_J1, agv, tech_X]
    forbidden_agents: [tech_K, arm_K1]

  - name: tie rod bent
    why: a bent tie rod is scrap; it is unbolted and a new one fitted (a straightening step is wrong)
    required:
      - {action: remove, object: steering_column, agent: tech_X, duration_s: [10, 25]}
      - {action: replace, object: steering_column, agent: tech_X, duration_s: [15, 30]}
    allowed_agents: [tech_X, arm_F1, agv]
    forbidden_agents: [tech_E, arm_E1, arm_G1]

  - name: fuel tank dented
    why: the dented tank is lifted off and set aside as reject; a new tank is then picked and placed (derived redo)
    required:
      - {action: remove, object: fuel_tank, agent: arm_H1, duration_s: [5, 10]}
      - {action: discard, object: fuel_tank, agent: arm_H1, duration_s: [3, 8]}
    allowed_agents: [arm_H1, tech_H, agv, tech_X]
    forbidden_agents: [tech_I, arm_I1, arm_G2]

  - name: right A-arm casting crack
    why: the cracked A-arm is unbolted and lifted out, a new one is set in and bolted
    required:
      - {action: remove, object: front_suspension, agent: tech_E, duration_s: [6, 12]}
      - {action: remove, object: front_suspension, agent: arm_E1, duration_s: [4, 9]}
      - {action: replace, object: front_suspension, agent: arm_E1, duration_s: [6, 11]}
      - {action: fasten, object: front_suspension, agent: tech_E, duration_s: [10, 16]}
    allowed_agents: [tech_E, arm_E1, agv, tech_X]
    forbidden_agents: [arm_F1, arm_D1, tech_C]

  - name: frame weld cracked
    why: the seam is re-welded and ground at the repair cell by its technician; the weld inspection is repeated (derived redo)
    required:
      - {action: repair, object: frame, agent: tech_X, duration_s: [120, 300]}
      - {action: finish, object: frame, agent: tech_X, duration_s: [25, 60]}
    allowed_agents: [tech_X, tech_A, agv]
    forbidden_agents: [arm_A1, arm_B1]

  # ---- misc
  - name: pallet in the scanner field at A
    why: the station waits until the pallet is moved (about two minutes), then the arm marks the datums again
    required:
      - {action: wait, object: A_mark_datums, agent: [arm_A1, tech_A], duration_s: [60, 240]}
      - {action: reattempt, object: A_mark_datums, agent: arm_A1, duration_s: [4, 9]}
    allowed_agents: [arm_A1, tech_A, tech_X]
    forbidden_agents: [arm_B1, arm_B2]

  - name: nut runner calibration expired
    why: a calibrated tool is fetched and the left A-arm bolts are torqued again with it
    required:
      - {action: fetch, object: E_fasten_arm_left, agent: tech_E, duration_s: [45, 180]}
      - {action: fasten, object: front_suspension, agent: tech_E, duration_s: [10, 16]}
    allowed_agents: [tech_E, tech_X]
    forbidden_agents: [arm_E1, arm_F1]

  - name: engine serial does not scan
    why: a human enters the serial number by hand, then the engine insert continues
    required:
      - {action: enter_data, object: engine, agent: tech_X, duration_s: [15, 60]}
      - {action: reattempt, object: B_insert_engine, agent: arm_B1, duration_s: [10, 15]}
    allowed_agents: [tech_X, arm_B1, arm_B2]
    forbidden_agents: [tech_A, tech_C, arm_A1]

  - name: oil on the floor at G
    why: the floor is made safe by a human (about two minutes) before the arm resumes the front calipers
    required:
      - {action: clean, object: G_fasten_front_calipers, agent: tech_X, duration_s: [60, 240]}
      - {action: reattempt, object: G_fasten_front_calipers, agent: arm_G1, duration_s: [6, 11]}
    allowed_agents: [tech_X, arm_G1, arm_G2]
    forbidden_agents: [tech_H, arm_H1, arm_F1]

  - name: parts cart blocks the platform
    why: a human clears the aisle; the platform waits as long and then completes its trip (derived redo)
    required:
      - {action: move_aside, object: K_agv_transfer, agent: tech_K, duration_s: [10, 40]}
      - {action: wait, object: K_agv_transfer, agent: agv, duration_s: [10, 40]}
    allowed_agents: [tech_K, agv, tech_X]
    forbidden_agents: [arm_K1, arm_J1, arm_J2]

  - name: lamp out above station I
    why: the technician waits for the electrician (about five minutes), then routes the harness again
    required:
      - {action: wait, object: I_route_harness, agent: tech_I, duration_s: [120, 600]}
      - {action: reattempt, object: I_route_harness, agent: tech_I, duration_s: [20, 45]}
    allowed_agents: [tech_I, arm_I1, tech_X]
    forbidden_agents: [tech_H, tech_L]

  - name: fire alarm test
    why: every human leaves for about ten minutes and returns; robots get no new work
    required:
      - {action: set_unavailable, object: tech_A, until_s: [900, 1900]}
      - {action: set_unavailable, object: tech_C, until_s: [900, 1900]}
      - {action: set_unavailable, object: tech_E, until_s: [900, 1900]}
      - {action: set_unavailable, object: tech_H, until_s: [900, 1900]}
      - {action: set_unavailable, object: tech_I, until_s: [900, 1900]}
      - {action: set_unavailable, object: tech_K, until_s: [900, 1900]}
      - {action: set_unavailable, object: tech_L, until_s: [900, 1900]}
      - {action: set_unavailable, object: tech_X, until_s: [900, 1900]}
    allowed_agents: []
    forbidden_agents: [tech_A, tech_C, tech_E, tech_H, tech_I, tech_K, tech_L, tech_X]
