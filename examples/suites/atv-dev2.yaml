# A second development suite on the project's ATV line (mend eval, docs/eval.md): 30 contingencies,
# 6 per category, none of them among the scenarios of atv.yaml or atv-heldout.yaml. It is for work on the
# generators, next to atv.yaml; atv-heldout.yaml stays the held-back measure.
#
# The instructions were written by an author who did not read the generators' code or tests, the way a
# busy expert on the floor says them: any verb, agents by role, station or kind ("the other robot at G",
# "whoever's doing the wiring at I"), tasks in words, loose times ("twenty-odd seconds", "till the forklift
# is gone"), often two steps in one sentence. The failed tasks, parts and stations were chosen to differ from
# the two other suites where the cell allows it.
#
# Detection times (`at`) are on the cell clock of the nominal plan with mean durations (977 s) and fall inside
# the failed task's own run. `expect` holds the keys docs/eval.md lists; what each scenario requires beyond
# that (action + object, agents, duration ranges, return times) is in atv-dev2-requirements.yaml.
#
# No scenario has a `seed` of its own: the repository holds the project's seed set for this cell, none of them
# written for these contingencies.
suite: atv line second development suite
cell: ../cells/atv.yaml
requirements: atv-dev2-requirements.yaml
seeds:
  - ../repository/atv_agent_agv_battery_low.py
  - ../repository/atv_agent_arm_C1_fault.py
  - ../repository/atv_misc_fender_screw_missing.py
  - ../repository/atv_misc_vin_label_unreadable.py
  - ../repository/atv_motion_engine_insertion_blocked.py
  - ../repository/atv_motion_handlebar_misaligned.py
  - ../repository/atv_part_engine_leak.py
  - ../repository/atv_part_vent_hose_cracked.py
  - ../repository/atv_part_wheel_rim_dented.py
  - ../repository/atv_task_brake_bleeding.py
  - ../repository/atv_task_transmission_torque.py

scenarios:
  # ---- agent: an agent stops or leaves; its work goes to others, it gets none
  - name: arm_D1 drive fuse blown
    category: agent
    at: 246                        # D_pick_shock_left runs 244-250
    failed: D_pick_shock_left
    agent: arm_D1
    description: the left rear-shock robot lost power to its drives; maintenance found a blown fuse in its cabinet and has no spare on the shelf
    instruction: "The left shock robot at D is dead for the rest of the shift. Its neighbour on the right side picks and pushes in the left shock after doing its own, call it 6 and 9 seconds, and the swing arm bolt goes to the guy from the repair bay, twenty seconds or thereabouts."
    expect: {steps: [set_unavailable, reassign], unavailable: true, idle_agent: true, nothing_blocked: true, agents: [arm_D2, tech_X]}

  - name: tech_I called to the gate
    category: agent
    at: 650                        # I_connect_ignition runs 646-654
    agent: tech_I
    description: the wiring technician was paged to the gate to sign for a delivery of harnesses
    instruction: "Whoever's doing the wiring at I just got called down to the gate, figure twenty minutes before they're back. Meanwhile the roaming tech plugs in what's still open there, the ignition lead, the starter and the brake switch, roughly 8, 8 and 6 seconds apiece."
    expect: {steps: [set_unavailable, reassign], unavailable: true, idle_agent: true, nothing_blocked: true, agents: [tech_X]}

  - name: arm_G1 pendant dead
    category: agent
    at: 442                        # G_mount_front_calipers runs 440-450
    failed: G_mount_front_calipers
    agent: arm_G1
    description: the teach pendant of the front brake robot went black and the controller refuses to run without it
    instruction: "Lock out the front brake robot at G until further notice, maintenance won't look at that pendant before tomorrow. The other robot at G hangs the front calipers once the rear one is done, about ten seconds, nips them up in eight, and does the bleeding too, give it twenty."
    expect: {steps: [set_unavailable, reassign], unavailable: true, idle_agent: true, nothing_blocked: true, agents: [arm_G2, tech_X]}

  - name: arm_A1 needs a reteach
    category: agent
    at: 18                         # A_pick_frame runs 15-24
    failed: A_pick_frame
    agent: arm_A1
    description: the frame robot threw a collision alarm on its first move of the shift and its taught positions are no longer trusted
    instruction: "The frame robot at A is parked until someone reteaches it, no time on that. tech_A gets the frame off the cart with the hoist, around 20 s, and sets it down on the pins, 15; the repair-bay guy comes over and marks the datums with the template, half a minute."
    expect: {steps: [set_unavailable, reassign], unavailable: true, idle_agent: true, nothing_blocked: true, agents: [tech_A, tech_X]}

  - name: arm_B1 brake will not release
    category: agent
    at: 91                         # B_insert_engine runs 88-100
    failed: B_insert_engine
    agent: arm_B1
    description: after a safe stop the axis brakes of the engine robot do not release; the robot cannot move
    instruction: "arm_B1 went into a safe stop with a brake fault and nobody's resetting that today. The engine goes in with the hoist: the repair-bay tech does that, budget a minute. The other robot at B runs both mount bolts like always."
    expect: {steps: [set_unavailable, reassign], unavailable: true, idle_agent: true, nothing_blocked: true, agents: [tech_X, arm_B2]}

  - name: tech_A at the eye wash
    category: agent
    at: 36                         # A_inspect_welds runs 35-55
    failed: A_inspect_welds
    agent: tech_A
    description: "a spark got behind the frame inspector's glasses and he went to the eye-wash station"
    instruction: "Pull the weld inspector at A off the line for six minutes or so, he's at the eye wash. The roaming tech picks up the weld inspection, twenty-odd seconds; the clamp stays with the robot."
    expect: {steps: [set_unavailable, reassign], unavailable: true, idle_agent: true, nothing_blocked: true, agents: [tech_X]}


  # ---- task: a task ended but its result is wrong; it is corrected and done again
  - name: fuel line clamp not crimped
    category: task
    at: 554                        # H_connect_fuel_line runs 550-560
    failed: H_connect_fuel_line
    agent: tech_H
    part: fuel_tank
    description: the ear clamp on the fuel line is not crimped; the hose turns on its spigot by hand
    instruction: "That fuel line clamp never got crimped. Have the H tech pop it off, three seconds, crimp a new one on, ten-ish, and push the line home again."
    expect: {steps: [human], agents: [tech_H, tech_X], agents_not: [arm_H1]}

  - name: right shock bolt finger tight
    category: task
    at: 263                        # D_fasten_shock_right runs 259-267
    failed: D_fasten_shock_right
    agent: arm_D2
    part: rear_suspension
    description: the nut runner skipped its final stage on the lower bolt of the right rear shock; the bolt is only snug
    instruction: "The right rear shock's bottom bolt only got snugged, the runner skipped its last stage. Whichever robot bolted it runs it up to full torque again, eight seconds, and the left-hand D robot double-checks it, four."
    expect: {agents: [arm_D1, arm_D2, tech_X], agents_not: [arm_C1, arm_E1]}

  - name: short bolts on the rear caliper
    category: task
    at: 452                        # G_fasten_rear_caliper runs 449-456
    failed: G_fasten_rear_caliper
    agent: arm_G2
    part: brake_system
    description: the rear caliper was fastened with the shorter front-kit bolts; only three threads are engaged
    instruction: "Those rear caliper bolts are the short ones out of the front kit. The rear brake robot spins them out, 5 seconds, the repair-bay tech brings the long ones over from the rack, about 40 seconds, and then the robot runs them in, 7."
    expect: {steps: [remove, human], agents: [arm_G2, arm_G1, tech_X]}

  - name: rear fender screws stripped
    category: task
    at: 851                        # L_screw_rear_fender runs 847-857
    failed: L_screw_rear_fender
    agent: tech_L
    part: body_panels
    description: two of the rear fender screws spun in the plastic bosses and do not hold
    instruction: "Two of the rear fender screws are just spinning. tech_L backs them out, four seconds or so, and puts the oversize ones in, about twelve."
    expect: {steps: [human], agents: [tech_L, tech_X], agents_not: [tech_K, arm_K1]}

  - name: throttle lever upside down
    category: task
    at: 750                        # K_attach_throttle_lever runs 746-755
    failed: K_attach_throttle_lever
    agent: tech_K
    part: handlebar
    description: the throttle lever was clamped on upside down; the thumb paddle points at the rider
    instruction: "Station K's human flips the throttle: takes it off, five seconds, and puts it back on the right way up, nine."
    expect: {steps: [human], agents: [tech_K, tech_X], agents_not: [arm_K1]}

  - name: headlamp aimed high
    category: task
    at: 958                        # L_test_lights runs 954-962
    failed: L_test_lights
    agent: tech_L
    description: the light test shows the headlamp beam about two degrees too high
    instruction: "Headlamp's pointing at the ceiling. tech_L winds the aim screw down, about fifteen seconds, and runs the light test over."
    expect: {steps: [human], agents: [tech_L, tech_X], agents_not: [tech_I, agv]}


  # ---- motion: a motion is stopped (contact, misalignment); the robot backs off and tries again
  - name: right shock bushing jammed
    category: motion
    at: 254                        # D_insert_shock_right runs 250-259
    failed: D_insert_shock_right
    agent: arm_D2
    description: the lower bushing of the right rear shock jammed on the mounting pin and arm_D2 stalled on its torque limit
    instruction: "Ease the right-hand D robot back off the pin, three or four seconds, then let it have another go at the shock, nine seconds."
    expect: {steps: [retreat, reattempt], agents: [arm_D2, arm_D1, tech_X]}

  - name: steering column gripped on the boss
    category: motion
    at: 382                        # F_pick_steering_column runs 379-385
    failed: F_pick_steering_column
    agent: arm_F1
    description: the gripper closed on the wiring boss of the steering column instead of the tube and the grip check failed
    instruction: "Steering robot lets go and goes back to its home spot, five seconds about, then grabs the column off the rack again, six."
    expect: {steps: [reattempt], agents: [arm_F1, tech_X]}

  - name: rear right wheel on the stud tips
    category: motion
    at: 697                        # J_place_wheel_rr runs 694-700
    failed: J_place_wheel_rr
    agent: arm_J2
    description: the holes of the rear right wheel did not line up with the studs and the arm pushed against their tips
    instruction: "The rear wheel arm backs the wheel off the stud tips, 2 s. The repair tech turns the hub round a few degrees till the studs line up, ten seconds maybe, and then the arm puts the wheel on again, 6."
    expect: {steps: [retreat, human, reattempt], agents: [arm_J2, arm_J1, tech_X]}

  - name: gripper hit the pallet post
    category: motion
    at: 155                        # C_pick_transmission runs 152-159
    failed: C_pick_transmission
    agent: arm_C1
    description: "on its approach to the transmission pallet the gripper struck the pallet's corner post and the arm stopped"
    instruction: "C's robot pulls up and away from the pallet, roughly 4 s, while tech_C swings the corner post out of the way, figure 8 s. After that the robot picks the transmission again, 7."
    expect: {steps: [retreat, human, reattempt], agents: [arm_C1, tech_C, tech_X]}

  - name: two mount brackets picked at once
    category: motion
    at: 82                         # B_pick_engine_mounts runs 80-85
    failed: B_pick_engine_mounts
    agent: arm_B2
    description: two engine mount brackets stuck together and came out of the bin in one pick; the weight check stopped arm_B2
    instruction: "Have the second engine robot drop the double pick back in the bin, about four seconds. The repair-bay tech pulls the brackets apart, fifteen seconds or so, and the robot picks again, 5."
    expect: {steps: [human, reattempt], agents: [arm_B2, arm_B1, tech_X]}

  - name: frame swinging on the hooks
    category: motion
    at: 18                         # A_pick_frame runs 15-24
    failed: A_pick_frame
    agent: arm_A1
    description: "the frame swung on the cart hooks as the robot closed in, and arm_A1 entered its own protective stop zone"
    instruction: "Send arm_A1 home, about six seconds, and while it's going tech_A steadies the frame on the cart, ten seconds. Then the robot picks it again, nine."
    expect: {steps: [human, reattempt], agents: [arm_A1, tech_A, tech_X]}


  # ---- part: a part is defective; it is repaired or exchanged (mend derives what must come off first)
  - name: sprocket teeth chipped
    category: part
    at: 210                        # C_connect_drive_chain runs 206-224
    failed: C_connect_drive_chain
    agent: tech_C
    part: rear_axle
    description: "putting the chain on, tech_C sees two chipped teeth on the rear axle sprocket"
    instruction: "Swap the sprocket, not the whole axle. The repair-bay tech unbolts the chipped one, 25 s-ish, and bolts a new sprocket on, say 35."
    expect: {steps: [remove, replace], agents: [tech_X, tech_C, arm_C1, agv]}

  - name: upper cover tab warped
    category: part
    at: 861                        # L_place_upper_cover runs 857-871
    failed: L_place_upper_cover
    agent: tech_L
    part: body_panels
    description: a mounting tab of the upper cover is warped and the cover will not sit flush
    instruction: "Bin that cover, it's warped. tech_L lifts it back off, six seconds, and the roaming tech brings a new one up from stores, about a minute; tech_L puts it on like normal."
    expect: {steps: [remove, human], agents: [tech_L, tech_X, agv]}

  - name: right shock reservoir dented
    category: part
    at: 247                        # D_pick_shock_right runs 244-250
    failed: D_pick_shock_right
    agent: arm_D2
    part: rear_suspension
    description: the pick camera shows a dent in the reservoir of the right rear shock
    instruction: "That right shock is junk. The D robot on the right drops it in the scrap bin, 4 s, and picks a fresh one off the rack, same 6 s as always."
    expect: {agents: [arm_D2, arm_D1, tech_X, agv], agents_not: [arm_C1]}

  - name: starter terminal crushed
    category: part
    at: 657                        # I_connect_starter runs 654-662
    failed: I_connect_starter
    agent: tech_I
    part: wiring_harness
    description: the ring terminal on the starter lead is crushed flat and will not go over the stud
    instruction: "Cut the crushed terminal off the starter lead and crimp a new one on: the wiring tech, about 25 s all in. Then he plugs it in."
    expect: {steps: [human], agents: [tech_I, tech_X], agents_not: [arm_I1, tech_H]}

  - name: rear brake hose chafed
    category: part
    at: 965                        # L_test_brakes runs 962-972
    failed: L_test_brakes
    agent: tech_L
    part: brake_system
    description: the brake test shows a soft rear brake; the rear brake hose is chafed through its cover
    instruction: "The rear brake hose is chafed through, it gets changed. tech_X takes the old hose out, forty seconds, puts a new one in, a minute, and then the brakes get tested again."
    expect: {steps: [remove, replace], agents: [tech_X, tech_L, agv, arm_G1, arm_G2]}

  - name: A-arm ball joint boot torn
    category: part
    at: 308                        # E_place_arm_right runs 305-313
    failed: E_place_arm_right
    agent: arm_E1
    part: front_suspension
    description: the rubber boot of the right A-arm ball joint is torn; grease is showing
    instruction: "The robot lifts the right A-arm back out, 6 s, and the E technician puts a new boot on the ball joint at the bench, forty-five seconds or so; then it goes in as usual."
    expect: {steps: [remove, human], agents: [arm_E1, tech_E, tech_X, agv]}


  # ---- misc: the cell, a tool or the surroundings stop the work
  - name: chain hoist parked in the robot zone
    category: misc
    at: 147                        # C_pick_rear_axle runs 144-152
    failed: C_pick_rear_axle
    agent: arm_C1
    description: "someone left the chain hoist hanging inside the drive-train robot's reach and its zone monitor stopped it"
    instruction: "arm_C1 holds until the repair tech has swung the hoist back to its bay, forty seconds or thereabouts; after that it grabs the rear axle again."
    expect: {steps: [human, reattempt], agents: [tech_X, arm_C1, tech_C]}

  - name: fuel vapour alarm at H
    category: misc
    at: 542                        # H_fasten_tank_straps runs 538-550
    failed: H_fasten_tank_straps
    agent: tech_H
    description: the fuel-vapour detector at station H alarms; the extraction fans run up
    instruction: "The sniffer at H went off. tech_H steps back and waits for the fans to clear it, call it three minutes, then carries on strapping the tank down."
    expect: {steps: [wait, reattempt], agents: [tech_H, arm_H1, tech_X]}

  - name: brake fluid drum empty
    category: misc
    at: 486                        # G_bleed_brakes runs 482-502
    failed: G_bleed_brakes
    agent: arm_G1
    description: "the bleeding unit sucks air: the brake fluid drum at station G has run dry"
    instruction: "Drum's empty. The bleeding robot sits tight while the repair tech fetches a new drum from stores, about four minutes, then it bleeds the brakes start to finish."
    expect: {steps: [human, reattempt], agents: [tech_X, arm_G1, arm_G2]}

  - name: loose nut in the wheel cell
    category: misc
    at: 691                        # J_place_wheel_fl runs 688-694
    failed: J_place_wheel_fl
    agent: arm_J1
    description: a wheel nut fell off the feeder and rolled into the robot zone at station J; the zone scanner stopped both arms
    instruction: "A wheel nut rolled into the J robot zone. Both robots freeze till the repair-bay tech has picked it up off the floor, thirty seconds or so, then the front robot puts the front left wheel on again."
    expect: {steps: [human, reattempt], agents: [tech_X, arm_J1, arm_J2]}

  - name: brake rig not zeroed
    category: misc
    at: 963                        # L_test_brakes runs 962-972
    failed: L_test_brakes
    agent: tech_L
    description: "the roller brake tester at station L refuses to start: its daily zero has not been done"
    instruction: "The brake rig at L won't run until it's been zeroed for the day. tech_L zeroes it, twenty seconds about, and does the brake test over."
    expect: {steps: [human, reattempt], agents: [tech_L, tech_X]}

  - name: aisle closed for a truck
    category: misc
    at: 570                        # I_agv_transfer runs 566-584
    failed: I_agv_transfer
    agent: agv
    description: "a delivery truck is being unloaded across the aisle between stations H and I; the forklift blocks the platform's path"
    instruction: "They're unloading a truck across the aisle between H and I. The platform sits where it is till the forklift is gone, around four minutes, then takes the chassis on to I."
    expect: {steps: [wait], agents: [agv, tech_X]}
