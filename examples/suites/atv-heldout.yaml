# A held-back evaluation suite on the project's ATV line (mend eval, docs/eval.md): 35 contingencies,
# 7 per category, none of them among the 50 of atv.yaml, and none seeding the repository.
#
# The wording of every `instruction` was written before the offline generators (the instruction reader
# and the case-based generator) were changed, by an author who did not read their code, their tests or
# the instructions of atv.yaml. It is written the way people on a line talk: any verb, agents named by
# role, kind, station or task, tasks named in words, loose times. It must not be tuned on: do not edit
# an instruction because a generator fails on it. Fix the generator, or report the failure.
#
# Detection times (`at`) are on the cell clock of the nominal plan with mean durations (977 s); most fall
# inside the failed task's own run, which is where a cell's monitor notices a fault. `expect` states what an
# acceptable procedure must have with the keys docs/eval.md lists; what each scenario requires beyond that
# (verb + object, agents, duration ranges) is in atv-heldout-requirements.yaml.
#
# No scenario has a `seed` of its own: the repository holds the project's seed set for this cell (`seeds:`,
# the approved procedures `make demo` imports), none of them written for these contingencies, so what the
# generators find there are examples to adapt, never a scenario's own answer.
suite: atv line held-back contingencies
split: held-back
cell: ../cells/atv.yaml
requirements: atv-heldout-requirements.yaml
negatives: atv-negative/manifest.yaml
positives: atv-positive/manifest.yaml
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
  - name: arm_H1 safety circuit fault
    category: agent
    at: 532                        # H_place_fuel_tank runs 529-538
    failed: H_place_fuel_tank
    agent: arm_H1
    description: the fuel-tank robot froze halfway through placing the tank; its pendant shows a safety-circuit error that will not reset
    instruction: Take the fuel tank robot out of service until maintenance has had a look at it. The technician at station H sets the tank in by hand, which takes him about 14 s, and straps it down afterwards as usual.
    expect: {steps: [set_unavailable, reassign], unavailable: true, idle_agent: true, nothing_blocked: true, agents: [tech_H, tech_X]}

  - name: tech_K at first aid
    category: agent
    at: 760                        # K_attach_brake_levers runs 755-766
    agent: tech_K
    description: the operator at station K cut his finger on a lever bracket and has gone to first aid
    instruction: "The human at station K is away for about ten minutes. In the meantime the repair technician finishes the brake levers (13 s) and then tightens the handlebar clamp, 14 s. The robot that places the seat can fasten it too: give it 9 s."
    expect: {steps: [set_unavailable, reassign], unavailable: true, idle_agent: true, nothing_blocked: true, agents: [tech_X, arm_K1]}

  - name: arm_E1 encoder lost
    category: agent
    at: 300                        # E_place_arm_left runs 297-305
    failed: E_place_arm_left
    agent: arm_E1
    description: arm_E1 lost its wrist encoder position and halted with the left A-arm still in the gripper
    instruction: arm_E1 is down until further notice. Let tech_E do its jobs; placing each A-arm by hand takes him around 11 s and putting the front shocks in about 15 s.
    expect: {steps: [set_unavailable, reassign], unavailable: true, idle_agent: true, nothing_blocked: true, agents: [tech_E, tech_X]}

  - name: tech_L wrist strain
    category: agent
    at: 830                        # L_place_rear_fender runs 825-837
    failed: L_place_rear_fender
    agent: tech_L
    description: the body-panel technician strained his wrist lifting the rear fender and is out for the rest of the shift
    instruction: "tech_L goes home. Send the roaming technician to station L for everything that is left there: the fenders and the upper cover (14 s to place and 12 s to screw each), the fastener inspection, 40 s, the fuel fill, 25 s, the light and brake tests, 8 s and 10 s, and the VIN label, 5 s."
    expect: {steps: [set_unavailable, reassign], unavailable: true, idle_agent: true, nothing_blocked: true, agents: [tech_X]}

  - name: arm_J1 transducer fault
    category: agent
    at: 703                        # J_fasten_wheel_fl runs 700-710
    failed: J_fasten_wheel_fl
    agent: arm_J1
    description: the nut runner on the front-wheel robot reports a torque transducer fault and the arm stops
    instruction: Stop the front wheel robot. The robot doing the rear wheels at J takes over both front wheels once its own are on, 6 s to place and 10 s to fasten each, and it runs the torque check as well.
    expect: {steps: [set_unavailable, reassign], unavailable: true, idle_agent: true, nothing_blocked: true, agents: [arm_J2]}

  - name: tech_C called to the office
    category: agent
    at: 185                        # C_fasten_rear_axle runs 180-194
    failed: C_fasten_rear_axle
    agent: tech_C
    description: the drive-train operator was called to the supervisor's office in the middle of the axle bolts
    instruction: tech_C should be back in roughly five minutes. Until then the drive-train robot takes over the rear axle bolts, allow it 16 s, and tech_X comes across from the repair cell to hook up the drive chain, 20 s.
    expect: {steps: [set_unavailable, reassign], unavailable: true, idle_agent: true, nothing_blocked: true, agents: [arm_C1, tech_X]}

  - name: agv scanner dirty
    category: agent
    at: 675                        # J_agv_transfer runs 668-688
    failed: J_agv_transfer
    agent: agv
    description: the platform stopped between stations I and J; its safety scanner window is smeared with grease
    instruction: The platform is out for about a quarter of an hour while its scanner is cleaned and tested. Nobody else carries the chassis; the line simply waits for it.
    expect: {steps: [set_unavailable], unavailable: true, idle_agent: true, nothing_blocked: true}

  # ---- task: a task ended but its result is wrong; it is corrected and done again
  - name: front left nuts under torque
    category: task
    at: 724                        # J_check_wheel_torque runs 720-728
    failed: J_check_wheel_torque
    agent: arm_J1
    part: wheel_fl
    description: the torque check finds two nuts of the front left wheel below spec
    instruction: The front wheel robot re-torques the front left wheel nuts, 10 s, and then the torque check is run once more, 8 s.
    expect: {agents: [arm_J1, arm_J2, tech_X], agents_not: [tech_K, tech_L]}

  - name: front shock bolt spinning
    category: task
    at: 355                        # E_fasten_front_shocks runs 347-361
    failed: E_fasten_front_shocks
    agent: tech_E
    part: front_suspension
    description: the upper bolt of the right front shock spins freely; the nut behind the bracket was not held
    instruction: tech_E holds the nut with a spanner and does the shock bolts up again. Allow him 20 s.
    expect: {steps: [human], agents: [tech_E, arm_E1, tech_X]}

  - name: handlebar clamp under torque
    category: task
    at: 772                        # K_fasten_handlebar runs 766-778
    failed: K_fasten_handlebar
    agent: tech_K
    part: handlebar
    description: the click wrench was still on the seat setting, so the handlebar clamp bolts are under torque
    instruction: Have the station K operator set his wrench back to 25 Nm, about 5 s, and re-torque the four clamp bolts, 12 s.
    expect: {steps: [human], agents: [tech_K, tech_X], agents_not: [arm_K1]}

  - name: ignition and starter plugs swapped
    category: task
    at: 658                        # I_connect_starter runs 654-662, right after the ignition
    failed: I_connect_ignition
    agent: tech_I
    part: wiring_harness
    description: the ignition lead went onto the starter socket; the starter plug cannot go in
    instruction: tech_I unplugs the ignition lead (3 s) and pushes it onto the right socket until it clicks, 8 s. The starter is then connected as normal.
    expect: {steps: [human], agents: [tech_I, tech_X]}

  - name: fuel tank only half full
    category: task
    at: 945                        # L_fill_fuel runs 929-954
    failed: L_fill_fuel
    agent: tech_L
    part: fuel_tank
    description: the filling nozzle clicked off early and the gauge reads half full
    instruction: tech_L tops the tank up to the mark. Roughly 15 seconds.
    expect: {steps: [human], agents: [tech_L, tech_X], agents_not: [agv]}

  - name: engine mount bolt cross-threaded
    category: task
    at: 103                        # B_fasten_mount_left runs 100-106
    failed: B_fasten_mount_left
    agent: arm_B2
    part: engine
    description: the left engine mount bolt went in cross-threaded and stalled the nut runner
    instruction: arm_B2 backs the bolt out, 4 s. tech_X chases the thread in the mount with a tap, about half a minute, and then the robot runs a new bolt in, 6 s.
    expect: {steps: [human], agents: [arm_B2, arm_B1, tech_X], agents_not: [tech_A, tech_C]}

  - name: frame clamp half closed
    category: task
    at: 34                         # A_clamp_frame runs 31-35
    failed: A_clamp_frame
    agent: arm_A1
    description: the fixture clamp at the rear left corner of the frame did not close all the way
    instruction: arm_A1 opens the clamp and closes it again, 2 s and 4 s.
    expect: {agents: [arm_A1, tech_A, tech_X]}

  # ---- motion: a motion is stopped (contact, misalignment); the robot backs off and tries again
  - name: rear axle sprocket catches
    category: motion
    at: 164                        # C_insert_rear_axle runs 159-169
    failed: C_insert_rear_axle
    agent: arm_C1
    description: the sprocket of the rear axle catches on the frame cross tube during insertion and arm_C1 stops on force
    instruction: arm_C1 retracts the axle a few centimetres along its line, about 3 s, then comes in again slowly and inserts it, 14 s.
    expect: {steps: [retreat, reattempt], agents: [arm_C1, tech_C, tech_X]}

  - name: front shock eye misses bracket
    category: motion
    at: 342                        # E_insert_front_shocks runs 337-347
    failed: E_insert_front_shocks
    agent: arm_E1
    description: the upper eye of the front shock misses its bracket by a few millimetres and the robot stops on contact
    instruction: The front suspension robot backs off 4 s, tech_E lines the shock eye up by hand, 6 s, and the robot puts the shocks in again, 10 s.
    expect: {steps: [retreat, reattempt], agents: [arm_E1, tech_E, tech_X]}

  - name: rear left wheel tilted on hub
    category: motion
    at: 691                        # J_place_wheel_rl runs 688-694
    failed: J_place_wheel_rl
    agent: arm_J2
    description: the rear left wheel went onto the hub tilted and the robot's force limit tripped
    instruction: "The rear wheel robot pulls the wheel straight back off the studs and re-homes: 3 s, then 5 s. Then it places the wheel again, 6 s."
    expect: {steps: [retreat, reattempt], agents: [arm_J2, arm_J1, tech_X]}

  - name: harness snagged on frame edge
    category: motion
    at: 590                        # I_place_harness runs 584-594
    failed: I_place_harness
    agent: arm_I1
    description: the robot at station I dragged a harness connector over the frame edge and stopped when it snagged
    instruction: Halt arm_I1 and move it clear, 3 s. The wiring technician frees the connector, about 10 s, and finishes laying the harness in by hand, 14 s.
    expect: {steps: [retreat, human], agents: [arm_I1, tech_I, tech_X]}

  - name: fuel tank slipped in gripper
    category: motion
    at: 526                        # H_pick_fuel_tank runs 522-529
    failed: H_pick_fuel_tank
    agent: arm_H1
    description: the fuel tank slipped in the gripper during the pick and now hangs at an angle
    instruction: The robot that handles the fuel tank lowers it back onto the rack, 5 s, and takes it again with the gripper re-centred, 7 s.
    expect: {steps: [reattempt], agents: [arm_H1, tech_H, tech_X]}

  - name: engine pick off target
    category: motion
    at: 84                         # B_pick_engine runs 80-88
    failed: B_pick_engine
    agent: arm_B1
    description: arm_B1 missed the lifting eye of the engine; the pallet was pushed a few millimetres off its stop
    instruction: tech_X pushes the pallet back against its stop, 15 s. Meanwhile arm_B1 goes back to its home position, 10 s; after that it picks the engine again, 8 s.
    expect: {steps: [retreat, reattempt, human], agents: [arm_B1, arm_B2, tech_X]}

  - name: rear caliper hits the disc
    category: motion
    at: 445                        # G_mount_rear_caliper runs 440-449
    failed: G_mount_rear_caliper
    agent: arm_G2
    description: the rear caliper strikes the edge of the disc on its way in and arm_G2 stops
    instruction: arm_G2 withdraws the caliper, 3 s, waits a second for the disc to stop rocking, and mounts it again on a slower path, 11 s.
    expect: {steps: [retreat, reattempt], agents: [arm_G2, arm_G1, tech_X]}

  # ---- part: a part is defective; it is repaired or exchanged (mend derives what must come off first)
  - name: handlebar bent
    category: part
    at: 770                        # K_fasten_handlebar runs 766-778
    failed: K_fasten_handlebar
    agent: tech_K
    part: handlebar
    description: the handlebar is bent on the right side; the grip end sits about 8 mm low
    instruction: "Scrap the bent bar: the technician at the repair cell takes it off, about 8 s, and fits a new handlebar from stock, 12 s."
    expect: {steps: [remove, replace], agents: [tech_X, tech_K, arm_K1, agv]}

  - name: master cylinder cracked
    category: part
    at: 478                        # G_connect_master_cylinder runs 474-482
    failed: G_connect_master_cylinder
    agent: arm_G2
    part: brake_system
    description: brake fluid seeps from a hairline crack in the master cylinder reservoir
    instruction: Swap the master cylinder. tech_X takes the cracked one out in about 20 s and installs a new unit, 30 s; the brake robot then connects it as usual.
    expect: {steps: [remove, replace], agents: [tech_X, arm_G1, arm_G2, agv]}

  - name: rear left tyre soft
    category: part
    at: 705                        # J_fasten_wheel_rl runs 700-710
    failed: J_fasten_wheel_rl
    agent: arm_J2
    part: wheel_rl
    description: the rear left tyre is soft; the valve core leaks
    instruction: Take the rear left wheel off and put a new one on, 6 s and 6 s for the rear wheel robot, then it fastens it again.
    expect: {steps: [remove, replace], agents: [arm_J2, arm_J1, agv, tech_X]}

  - name: tie rod bent
    category: part
    at: 412                        # F_connect_tie_rods runs 406-420
    failed: F_connect_tie_rods
    agent: arm_F1
    part: steering_column
    description: the left tie rod is bent and its ball joint will not line up with the steering knuckle
    instruction: The repair technician unbolts the left tie rod, 15 s, and fits a new one, 20 s. Do not straighten it, a bent tie rod is scrap.
    expect: {steps: [remove, replace], agents: [tech_X, arm_F1, agv]}

  - name: fuel tank dented
    category: part
    at: 535                        # H_place_fuel_tank runs 529-538
    failed: H_place_fuel_tank
    agent: arm_H1
    part: fuel_tank
    description: the fuel tank has a dent on its underside, probably from the pallet
    instruction: arm_H1 lifts the dented tank off again (7 s) and puts it on the reject cart, 5 s. A fresh tank is then picked and placed as usual.
    expect: {steps: [remove], agents: [arm_H1, tech_H, agv, tech_X]}

  - name: right A-arm casting crack
    category: part
    at: 330                        # E_fasten_arm_right runs 325-337
    failed: E_fasten_arm_right
    agent: tech_E
    part: front_suspension
    description: a casting crack shows next to the bushing of the right A-arm
    instruction: Replace the right A-arm. tech_E unbolts it, 8 s, the arm robot lifts it out, 6 s, and sets a new one in, 8 s; then tech_E bolts it up, 12 s.
    expect: {steps: [remove, replace], agents: [tech_E, arm_E1, agv, tech_X]}

  - name: frame weld cracked
    category: part
    at: 50                         # A_inspect_welds runs 35-55
    failed: A_inspect_welds
    agent: tech_A
    part: frame
    description: the weld inspection finds a crack in the seam of the front cross member
    instruction: Send the frame over to the repair cell. There tech_X re-welds the seam, about three minutes, and grinds it flush, 40 s; after that the welds get inspected again.
    expect: {steps: [human], agents: [tech_X, tech_A, agv], agents_not: [arm_A1]}

  # ---- misc: the cell, a tool or the surroundings stop the work
  - name: pallet in the scanner field at A
    category: misc
    at: 38                         # A_mark_datums runs 35-41
    failed: A_mark_datums
    agent: arm_A1
    description: a forklift left a pallet inside the area scanner field at station A and arm_A1 halted
    instruction: Everything at A halts until the forklift driver has moved the pallet, around two minutes. Then the robot carries on marking the datums.
    expect: {steps: [wait, reattempt], agents: [arm_A1, tech_A, tech_X]}

  - name: nut runner calibration expired
    category: misc
    at: 318                        # E_fasten_arm_left runs 313-325
    failed: E_fasten_arm_left
    agent: tech_E
    description: the calibration sticker of the station E nut runner expired yesterday and quality will not accept its torques
    instruction: tech_E fetches the calibrated spare from the tool crib, about 90 s, and re-torques the left A-arm bolts with it, 12 s.
    expect: {steps: [human], agents: [tech_E, tech_X]}

  - name: engine serial does not scan
    category: misc
    at: 95                         # B_insert_engine runs 88-100
    failed: B_insert_engine
    agent: arm_B1
    description: the barcode of the engine serial number will not scan, and traceability blocks the insert
    instruction: Somebody keys the serial in by hand. The roaming technician types it at the station B terminal, roughly 30 s, and the insert continues.
    expect: {steps: [human, reattempt], agents: [tech_X, arm_B1, arm_B2], agents_not: [tech_A, tech_C]}

  - name: oil on the floor at G
    category: misc
    at: 454                        # G_fasten_front_calipers runs 450-458
    failed: G_fasten_front_calipers
    agent: arm_G1
    description: a hydraulic hose of the fixture at station G drips oil and the floor in the robot zone is slippery
    instruction: Stop station G. tech_X spreads absorbent and wipes the floor, about two minutes, then the brake robot resumes the front calipers.
    expect: {steps: [human, reattempt], agents: [tech_X, arm_G1, arm_G2]}

  - name: parts cart blocks the platform
    category: misc
    at: 735                        # K_agv_transfer runs 728-746
    failed: K_agv_transfer
    agent: agv
    description: a parts cart left in the aisle blocks the platform's path to station K
    instruction: The technician at station K pushes the cart out of the way, 20 s; the platform waits for that and then drives on.
    expect: {steps: [human, wait], agents: [tech_K, agv, tech_X]}

  - name: lamp out above station I
    category: misc
    at: 600                        # I_route_harness runs 594-624
    failed: I_route_harness
    agent: tech_I
    description: the overhead lamp above station I went out; the technician cannot see the clip positions
    instruction: tech_I waits for the electrician, five minutes or so, then resumes routing the harness.
    expect: {steps: [wait, reattempt], agents: [tech_I, arm_I1, tech_X]}

  - name: fire alarm test
    category: misc
    at: 640                        # I_connect_lights runs 636-646
    failed: I_connect_lights
    agent: tech_I
    description: the scheduled fire alarm test sounds and the people on the line have to assemble outside
    instruction: Every human on the line steps out for ten minutes or so. The robots finish the move they are in and wait.
    expect: {steps: [set_unavailable], unavailable: true, nothing_blocked: true}
