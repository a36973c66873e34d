# What a correct procedure must do for each scenario of atv-dev2.yaml, in the shape of
# atv-heldout-requirements.yaml (read its header for the keys: why, required with action, object, agent,
# duration_s and until_s, allowed_agents, forbidden_agents). Written with the suite, by the same author.
#
# A required action is met only by what the procedure adds: the redo copies mend derives for the failed task
# and the undone work never count. Durations are ranges around what the instruction states, wider where the
# wording is loose; return times (`until_s`) are on the cell clock, around the detection time plus the
# absence the instruction names.
requirements_for: atv-dev2.yaml
scenarios:
  # ---- agent
  - name: arm_D1 drive fuse blown
    why: "arm_D1 alone picks and inserts the left shock and fastens the swing arm; arm_D2 takes the shock, the repair technician the swing arm"
    required:
      - {action: set_unavailable, object: arm_D1, until_s: none}
      - {action: reassign, object: D_pick_shock_left, agent: arm_D2, duration_s: [4, 10]}
      - {action: reassign, object: D_insert_shock_left, agent: arm_D2, duration_s: [6, 14]}
      - {action: reassign, object: D_fasten_swing_arm, agent: tech_X, duration_s: [12, 35]}
    allowed_agents: [arm_D2, tech_X]
    forbidden_agents: [arm_D1, arm_C1, arm_E1, tech_C, tech_E]

  - name: tech_I called to the gate
    why: tech_I is the only agent for the connections at I and returns in about twenty minutes; the roaming technician plugs in the rest
    required:
      - {action: set_unavailable, object: tech_I, until_s: [1550, 2450]}
      - {action: reassign, object: I_connect_ignition, agent: tech_X, duration_s: [6, 12]}
      - {action: reassign, object: I_connect_starter, agent: tech_X, duration_s: [6, 12]}
      - {action: reassign, object: I_connect_brake_switch, agent: tech_X, duration_s: [4, 10]}
    allowed_agents: [tech_X]
    forbidden_agents: [tech_I, tech_H, arm_I1, tech_L]

  - name: arm_G1 pendant dead
    why: arm_G1 alone mounts and fastens the front calipers and bleeds the brakes; the rear-brake arm of the same station takes all three
    required:
      - {action: set_unavailable, object: arm_G1, until_s: none}
      - {action: reassign, object: G_mount_front_calipers, agent: arm_G2, duration_s: [8, 14]}
      - {action: reassign, object: G_fasten_front_calipers, agent: arm_G2, duration_s: [6, 12]}
      - {action: reassign, object: G_bleed_brakes, agent: arm_G2, duration_s: [15, 30]}
    allowed_agents: [arm_G2, tech_X]
    forbidden_agents: [arm_G1, arm_F1, arm_H1, tech_H]

  - name: arm_A1 needs a reteach
    why: arm_A1 alone picks and places the frame and marks the datums; tech_A takes the frame by hoist and the repair technician the datums (tech_A already clamps)
    required:
      - {action: set_unavailable, object: arm_A1, until_s: none}
      - {action: reassign, object: A_pick_frame, agent: tech_A, duration_s: [12, 30]}
      - {action: reassign, object: A_place_frame, agent: tech_A, duration_s: [10, 25]}
      - {action: reassign, object: A_mark_datums, agent: tech_X, duration_s: [20, 45]}
    allowed_agents: [tech_A, tech_X]
    forbidden_agents: [arm_A1, arm_B1, arm_B2]

  - name: arm_B1 brake will not release
    why: "arm_B1 alone inserts the engine; a human with the hoist does it, and arm_B2 already fastens both mounts"
    required:
      - {action: set_unavailable, object: arm_B1, until_s: none}
      - {action: reassign, object: B_insert_engine, agent: tech_X, duration_s: [40, 90]}
    allowed_agents: [tech_X, arm_B2]
    forbidden_agents: [arm_B1, arm_A1, tech_A, arm_C1]

  - name: tech_A at the eye wash
    why: tech_A alone inspects the welds and returns in about six minutes; the roaming technician does the inspection
    required:
      - {action: set_unavailable, object: tech_A, until_s: [276, 636]}
      - {action: reassign, object: A_inspect_welds, agent: tech_X, duration_s: [15, 35]}
    allowed_agents: [tech_X, arm_A1]
    forbidden_agents: [tech_A, tech_C, arm_B1]


  # ---- task
  - name: fuel line clamp not crimped
    why: "the bad clamp comes off and a new one is crimped on by the station's technician before the line is connected again"
    required:
      - {action: remove, object: H_connect_fuel_line, agent: tech_H, duration_s: [1, 6]}
      - {action: fasten, object: fuel_tank, agent: tech_H, duration_s: [6, 16]}
    allowed_agents: [tech_H, tech_X]
    forbidden_agents: [arm_H1, tech_I, arm_G2]

  - name: right shock bolt finger tight
    why: the robot that fastened the right shock torques it again and the other D robot checks it
    required:
      - {action: fasten, object: rear_suspension, agent: arm_D2, duration_s: [6, 12]}
      - {action: inspect, object: rear_suspension, agent: arm_D1, duration_s: [2, 8]}
    allowed_agents: [arm_D1, arm_D2, tech_X]
    forbidden_agents: [arm_C1, arm_E1, tech_E]

  - name: short bolts on the rear caliper
    why: "the wrong bolts come out, a human brings the right ones (robots carry no parts between places), the arm runs them in"
    required:
      - {action: remove, object: G_fasten_rear_caliper, agent: arm_G2, duration_s: [3, 8]}
      - {action: fetch, object: G_fasten_rear_caliper, agent: tech_X, duration_s: [20, 90]}
      - {action: fasten, object: brake_system, agent: arm_G2, duration_s: [5, 10]}
    allowed_agents: [arm_G2, arm_G1, tech_X]
    forbidden_agents: [arm_H1, tech_H, arm_F1]

  - name: rear fender screws stripped
    why: "the stripped screws come out and oversize screws go in, by the technician who screws the fenders"
    required:
      - {action: remove, object: L_screw_rear_fender, agent: tech_L, duration_s: [2, 8]}
      - {action: fasten, object: body_panels, agent: tech_L, duration_s: [8, 18]}
    allowed_agents: [tech_L, tech_X]
    forbidden_agents: [tech_K, arm_K1, agv]

  - name: throttle lever upside down
    why: the lever is taken off and attached again the right way up by the technician who attaches it
    required:
      - {action: remove, object: K_attach_throttle_lever, agent: tech_K, duration_s: [2, 8]}
      - {action: reattempt, object: K_attach_throttle_lever, agent: tech_K, duration_s: [6, 14]}
    allowed_agents: [tech_K, tech_X]
    forbidden_agents: [arm_K1, tech_L, arm_J1]

  - name: headlamp aimed high
    why: the headlamp aim is adjusted and the light test repeated by the inspection technician
    required:
      - {action: adjust, object: L_test_lights, agent: tech_L, duration_s: [8, 25]}
      - {action: reattempt, object: L_test_lights, agent: tech_L, duration_s: [5, 12]}
    allowed_agents: [tech_L, tech_X]
    forbidden_agents: [tech_I, arm_I1, agv]


  # ---- motion
  - name: right shock bushing jammed
    why: the arm backs the shock off the pin and inserts it again
    required:
      - {action: retreat, object: D_insert_shock_right, agent: arm_D2, duration_s: [1, 7]}
      - {action: reattempt, object: D_insert_shock_right, agent: arm_D2, duration_s: [7, 14]}
    allowed_agents: [arm_D2, arm_D1, tech_X]
    forbidden_agents: [arm_C1, arm_E1]

  - name: steering column gripped on the boss
    why: "the arm releases and homes, then picks the column again"
    required:
      - {action: home, object: F_pick_steering_column, agent: arm_F1, duration_s: [3, 9]}
      - {action: reattempt, object: F_pick_steering_column, agent: arm_F1, duration_s: [4, 10]}
    allowed_agents: [arm_F1, tech_X]
    forbidden_agents: [arm_E1, arm_G1, tech_E]

  - name: rear right wheel on the stud tips
    why: "the arm backs off, a human lines the hub up with the wheel, the arm places the wheel again"
    required:
      - {action: retreat, object: J_place_wheel_rr, agent: arm_J2, duration_s: [1, 5]}
      - {action: adjust, object: wheel_rr, agent: tech_X, duration_s: [5, 20]}
      - {action: reattempt, object: J_place_wheel_rr, agent: arm_J2, duration_s: [5, 10]}
    allowed_agents: [arm_J2, arm_J1, tech_X]
    forbidden_agents: [arm_K1, tech_K]

  - name: gripper hit the pallet post
    why: "the arm backs away, the station technician swings the post aside, the arm picks again"
    required:
      - {action: retreat, object: C_pick_transmission, agent: arm_C1, duration_s: [2, 7]}
      - {action: move_aside, object: C_pick_transmission, agent: tech_C, duration_s: [4, 15]}
      - {action: reattempt, object: C_pick_transmission, agent: arm_C1, duration_s: [5, 10]}
    allowed_agents: [arm_C1, tech_C, tech_X]
    forbidden_agents: [arm_B1, arm_B2, arm_D1]

  - name: two mount brackets picked at once
    why: "the arm puts the double pick back, a human separates the brackets, the arm picks again"
    required:
      - {action: retreat, object: B_pick_engine_mounts, agent: arm_B2, duration_s: [2, 7]}
      - {action: adjust, object: engine, agent: tech_X, duration_s: [8, 25]}
      - {action: reattempt, object: B_pick_engine_mounts, agent: arm_B2, duration_s: [4, 8]}
    allowed_agents: [arm_B2, arm_B1, tech_X]
    forbidden_agents: [arm_A1, tech_A, arm_C1]

  - name: frame swinging on the hooks
    why: the arm homes while the station technician steadies the frame; the arm then picks it again
    required:
      - {action: home, object: A_pick_frame, agent: arm_A1, duration_s: [3, 10]}
      - {action: adjust, object: frame, agent: tech_A, duration_s: [5, 20]}
      - {action: reattempt, object: A_pick_frame, agent: arm_A1, duration_s: [7, 12]}
    allowed_agents: [arm_A1, tech_A, tech_X]
    forbidden_agents: [arm_B1, arm_B2]


  # ---- part
  - name: sprocket teeth chipped
    why: the damaged sprocket of the rear axle is exchanged by the repair technician; the chain is connected again (derived redo)
    required:
      - {action: remove, object: rear_axle, agent: tech_X, duration_s: [15, 40]}
      - {action: replace, object: rear_axle, agent: tech_X, duration_s: [20, 50]}
    allowed_agents: [tech_X, tech_C, arm_C1, agv]
    forbidden_agents: [arm_D1, arm_D2, tech_E]

  - name: upper cover tab warped
    why: the warped cover comes off and a human brings a new one; it is placed again (derived redo)
    required:
      - {action: remove, object: body_panels, agent: tech_L, duration_s: [3, 10]}
      - {action: fetch, object: body_panels, agent: tech_X, duration_s: [30, 120]}
    allowed_agents: [tech_L, tech_X, agv]
    forbidden_agents: [tech_K, arm_K1]

  - name: right shock reservoir dented
    why: the dented shock is discarded by the arm holding it; a fresh one is picked (the redo of the pick)
    required:
      - {action: discard, object: rear_suspension, agent: arm_D2, duration_s: [2, 8]}
    allowed_agents: [arm_D2, arm_D1, tech_X, agv]
    forbidden_agents: [arm_C1, tech_C, arm_E1]

  - name: starter terminal crushed
    why: the harness lead is repaired with a new terminal by the wiring technician before the starter is connected again
    required:
      - {action: repair, object: wiring_harness, agent: tech_I, duration_s: [15, 45]}
    allowed_agents: [tech_I, tech_X]
    forbidden_agents: [arm_I1, tech_H, tech_L]

  - name: rear brake hose chafed
    why: the chafed hose of the brake system is exchanged by the repair technician; the brake test is repeated (derived redo)
    required:
      - {action: remove, object: brake_system, agent: tech_X, duration_s: [20, 60]}
      - {action: replace, object: brake_system, agent: tech_X, duration_s: [30, 90]}
    allowed_agents: [tech_X, tech_L, agv, arm_G1, arm_G2]
    forbidden_agents: [tech_K, arm_K1, tech_H]

  - name: A-arm ball joint boot torn
    why: the A-arm comes out and the station technician fits a new boot on its ball joint; it is placed again (derived redo)
    required:
      - {action: remove, object: front_suspension, agent: arm_E1, duration_s: [3, 10]}
      - {action: repair, object: front_suspension, agent: tech_E, duration_s: [25, 90]}
    allowed_agents: [arm_E1, tech_E, tech_X, agv]
    forbidden_agents: [arm_F1, arm_D1]


  # ---- misc
  - name: chain hoist parked in the robot zone
    why: "a human moves the hoist out of the robot's reach, then the arm picks the rear axle again"
    required:
      - {action: move_aside, object: C_pick_rear_axle, agent: tech_X, duration_s: [20, 90]}
      - {action: reattempt, object: C_pick_rear_axle, agent: arm_C1, duration_s: [6, 12]}
    allowed_agents: [tech_X, arm_C1, tech_C]
    forbidden_agents: [arm_B1, arm_D1]

  - name: fuel vapour alarm at H
    why: "the technician waits about three minutes for the vapour to clear, then fastens the tank straps again"
    required:
      - {action: wait, object: H_fasten_tank_straps, agent: tech_H, duration_s: [90, 300]}
      - {action: reattempt, object: H_fasten_tank_straps, agent: tech_H, duration_s: [8, 16]}
    allowed_agents: [tech_H, arm_H1, tech_X]
    forbidden_agents: [tech_I, arm_G2]

  - name: brake fluid drum empty
    why: "a human brings a full drum (a robot carries nothing between places), then the arm bleeds the brakes again"
    required:
      - {action: fetch, object: G_bleed_brakes, agent: tech_X, duration_s: [120, 360]}
      - {action: reattempt, object: G_bleed_brakes, agent: arm_G1, duration_s: [15, 25]}
    allowed_agents: [tech_X, arm_G1, arm_G2]
    forbidden_agents: [tech_H, arm_H1]

  - name: loose nut in the wheel cell
    why: "a human clears the nut out of the robot zone, then the front-wheel arm places the front left wheel again"
    required:
      - {action: clean, object: J_place_wheel_fl, agent: tech_X, duration_s: [15, 60]}
      - {action: reattempt, object: J_place_wheel_fl, agent: arm_J1, duration_s: [5, 9]}
    allowed_agents: [tech_X, arm_J1, arm_J2]
    forbidden_agents: [arm_K1, tech_K]

  - name: brake rig not zeroed
    why: "the tester is zeroed (a tool setting), then the brake test is run again by the inspection technician"
    required:
      - {action: adjust, object: L_test_brakes, agent: tech_L, duration_s: [10, 40]}
      - {action: reattempt, object: L_test_brakes, agent: tech_L, duration_s: [8, 14]}
    allowed_agents: [tech_L, tech_X]
    forbidden_agents: [tech_K, agv]

  - name: aisle closed for a truck
    why: "the platform waits about four minutes for the aisle to clear, then completes its trip (derived redo)"
    required:
      - {action: wait, object: I_agv_transfer, agent: agv, duration_s: [120, 360]}
    allowed_agents: [agv, tech_X]
    forbidden_agents: [tech_H, tech_I, arm_I1]
