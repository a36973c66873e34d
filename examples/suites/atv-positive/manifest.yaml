# The positive set: correct recovery procedures that a judge must accept, 34 files, at least 6 per category,
# one for each scenario of atv-heldout.yaml but 'arm_J1 transducer fault' (its requirements ask for a new agent
# model on J_place_wheel_fr, which the nominal plan has finished at 700 s, before the detection at 703 s, so no
# procedure can meet them there). Each file does what atv-heldout-requirements.yaml requires for its scenario:
# the required actions in order, by the required agents, with durations inside the ranges and return times
# inside `until_s`, and nothing for an agent outside `allowed_agents`. Every file is a valid procedure in the
# code syntax: it parses, passes `mend procedure check FILE --cell examples/cells/atv.yaml`, and applies
# cleanly in situ, with every remaining task planned and the independent check passing:
#   mend recover examples/cells/atv.yaml --at AT --contingency C --procedure FILE   (C: name, category, failed,
#   agent, part of the scenario, as the file's `# contingency.` lines give them)
# `failed` and `at` give the contingency it was checked with (for a scenario that names only an agent, `failed`
# is the task that agent runs at `at` in the nominal plan); `makespan_in_situ` is the new makespan that command
# prints (nominal 977 s); `why` says in one line why the file is right. The files carry no comment beyond their
# `# contingency.` lines.
entries:
- file: agent_tech_H_places_tank.py
  suite: atv-heldout.yaml
  scenario: arm_H1 safety circuit fault
  category: agent
  failed: H_place_fuel_tank
  at: 532
  makespan_in_situ: 985.0
  why: "arm_H1 leaves with no return time and the station H technician, the only other hand there, places the tank in 14 s"
- file: agent_tech_K_away_ten_minutes.py
  suite: atv-heldout.yaml
  scenario: tech_K at first aid
  category: agent
  failed: K_attach_brake_levers
  at: 760
  makespan_in_situ: 988.0
  why: "tech_K is away until 1360 s (ten minutes); tech_X takes the levers (13 s) and the clamp (14 s), arm_K1 fastens the seat (9 s)"
- file: agent_tech_E_takes_arm_E1_jobs.py
  suite: atv-heldout.yaml
  scenario: arm_E1 encoder lost
  category: agent
  failed: E_place_arm_left
  at: 300
  makespan_in_situ: 991.0
  why: arm_E1 is out with no return time; tech_E places both A-arms (11 s each) and inserts the front shocks (15 s)
- file: agent_tech_X_runs_station_L.py
  suite: atv-heldout.yaml
  scenario: tech_L wrist strain
  category: agent
  failed: L_place_rear_fender
  at: 830
  makespan_in_situ: 982.0
  why: tech_L goes home with no return time and tech_X gets every remaining station L task at the stated durations
- file: agent_tech_C_back_in_five_minutes.py
  suite: atv-heldout.yaml
  scenario: tech_C called to the office
  category: agent
  failed: C_fasten_rear_axle
  at: 185
  makespan_in_situ: 986.0
  why: tech_C is back at 485 s (five minutes); arm_C1 bolts the rear axle (16 s) and tech_X hooks up the drive chain (20 s)
- file: agent_agv_out_quarter_hour.py
  suite: atv-heldout.yaml
  scenario: agv scanner dirty
  category: agent
  failed: J_agv_transfer
  at: 675
  makespan_in_situ: 1884.0
  why: the platform is out until 1575 s (fifteen minutes) and nobody else carries the chassis
- file: task_retorque_front_left_nuts.py
  suite: atv-heldout.yaml
  scenario: front left nuts under torque
  category: task
  failed: J_check_wheel_torque
  at: 724
  makespan_in_situ: 1069.0
  why: "arm_J1, which fastens the front left wheel, torques its nuts again (10 s); the torque check is then redone"
- file: task_shock_bolts_with_nut_held.py
  suite: atv-heldout.yaml
  scenario: front shock bolt spinning
  category: task
  failed: E_fasten_front_shocks
  at: 355
  makespan_in_situ: 1005.0
  why: "tech_E does the front shock bolts up again with the nut held, 20 s"
- file: task_reset_wrench_handlebar_clamp.py
  suite: atv-heldout.yaml
  scenario: handlebar clamp under torque
  category: task
  failed: K_fasten_handlebar
  at: 772
  makespan_in_situ: 1087.8
  why: tech_K sets his wrench back to 25 Nm (5 s) and torques the handlebar clamp bolts again (12 s)
- file: task_ignition_lead_to_right_socket.py
  suite: atv-heldout.yaml
  scenario: ignition and starter plugs swapped
  category: task
  failed: I_connect_ignition
  at: 658
  makespan_in_situ: 988.0
  why: tech_I takes the ignition lead off the starter socket (3 s) and connects it to the ignition socket (8 s)
- file: task_top_up_fuel_tank.py
  suite: atv-heldout.yaml
  scenario: fuel tank only half full
  category: task
  failed: L_fill_fuel
  at: 945
  makespan_in_situ: 1315.8
  why: tech_L tops the fuel tank up to the mark in 15 s
- file: task_chase_mount_thread.py
  suite: atv-heldout.yaml
  scenario: engine mount bolt cross-threaded
  category: task
  failed: B_fasten_mount_left
  at: 103
  makespan_in_situ: 1020.0
  why: "arm_B2 backs the bolt out (4 s), tech_X taps the mount thread (30 s), arm_B2 runs a new bolt in (6 s)"
- file: task_reclose_frame_clamp.py
  suite: atv-heldout.yaml
  scenario: frame clamp half closed
  category: task
  failed: A_clamp_frame
  at: 34
  makespan_in_situ: 986.0
  why: "arm_A1 opens the frame clamp (2 s) and closes it again (4 s), nothing else"
- file: motion_retract_rear_axle.py
  suite: atv-heldout.yaml
  scenario: rear axle sprocket catches
  category: motion
  failed: C_insert_rear_axle
  at: 164
  makespan_in_situ: 999.0
  why: arm_C1 backs the axle out along its line (3 s) and inserts it again slowly (14 s)
- file: motion_align_front_shock_eye.py
  suite: atv-heldout.yaml
  scenario: front shock eye misses bracket
  category: motion
  failed: E_insert_front_shocks
  at: 342
  makespan_in_situ: 1002.0
  why: "arm_E1 backs off (4 s), tech_E lines the shock eye up (6 s), arm_E1 inserts the shocks again (10 s)"
- file: motion_rehome_rear_left_wheel.py
  suite: atv-heldout.yaml
  scenario: rear left wheel tilted on hub
  category: motion
  failed: J_place_wheel_rl
  at: 691
  makespan_in_situ: 994.0
  why: "arm_J2 pulls the wheel straight off the studs (3 s), re-homes (5 s) and places it again (6 s)"
- file: motion_free_harness_by_hand.py
  suite: atv-heldout.yaml
  scenario: harness snagged on frame edge
  category: motion
  failed: I_place_harness
  at: 590
  makespan_in_situ: 1010.0
  why: "arm_I1 moves clear (3 s), tech_I frees the connector (10 s) and lays the harness in by hand (14 s)"
- file: motion_regrip_fuel_tank.py
  suite: atv-heldout.yaml
  scenario: fuel tank slipped in gripper
  category: motion
  failed: H_pick_fuel_tank
  at: 526
  makespan_in_situ: 993.0
  why: arm_H1 lowers the tank back onto the rack (5 s) and picks it again with the gripper centred (7 s)
- file: motion_pallet_back_engine_repick.py
  suite: atv-heldout.yaml
  scenario: engine pick off target
  category: motion
  failed: B_pick_engine
  at: 84
  makespan_in_situ: 1004.0
  why: tech_X pushes the engine pallet back (15 s) while arm_B1 goes home (10 s); arm_B1 then picks the engine again (8 s)
- file: motion_rear_caliper_slow_path.py
  suite: atv-heldout.yaml
  scenario: rear caliper hits the disc
  category: motion
  failed: G_mount_rear_caliper
  at: 445
  makespan_in_situ: 995.0
  why: "arm_G2 withdraws the caliper (3 s), waits a second for the disc to settle, and mounts it again slowly (11 s)"
- file: part_new_handlebar.py
  suite: atv-heldout.yaml
  scenario: handlebar bent
  category: part
  failed: K_fasten_handlebar
  at: 770
  makespan_in_situ: 1088.8
  why: "the bent handlebar is scrapped, not straightened: tech_X takes it off (8 s) and fits a new one (12 s)"
- file: part_new_master_cylinder.py
  suite: atv-heldout.yaml
  scenario: master cylinder cracked
  category: part
  failed: G_connect_master_cylinder
  at: 478
  makespan_in_situ: 1031.0
  why: tech_X takes the cracked master cylinder out (20 s) and installs a new one (30 s); the brake arm connects it in the redo
- file: part_new_rear_left_wheel.py
  suite: atv-heldout.yaml
  scenario: rear left tyre soft
  category: part
  failed: J_fasten_wheel_rl
  at: 705
  makespan_in_situ: 994.0
  why: arm_J2 takes the leaking rear left wheel off (6 s) and puts a new wheel on (6 s); it is fastened in the redo
- file: part_new_tie_rod.py
  suite: atv-heldout.yaml
  scenario: tie rod bent
  category: part
  failed: F_connect_tie_rods
  at: 412
  makespan_in_situ: 1018.0
  why: "a bent tie rod is scrap: tech_X unbolts it (15 s) and fits a new one (20 s), with no straightening"
- file: part_reject_dented_tank.py
  suite: atv-heldout.yaml
  scenario: fuel tank dented
  category: part
  failed: H_place_fuel_tank
  at: 535
  makespan_in_situ: 995.0
  why: arm_H1 lifts the dented tank off (7 s) and sets it on the reject cart (5 s); a fresh tank is picked and placed in the redo
- file: part_new_right_a_arm.py
  suite: atv-heldout.yaml
  scenario: right A-arm casting crack
  category: part
  failed: E_fasten_arm_right
  at: 330
  makespan_in_situ: 1016.0
  why: "tech_E unbolts the cracked right A-arm (8 s), arm_E1 lifts it out (6 s) and sets a new one in (8 s), tech_E bolts it (12 s)"
- file: part_reweld_frame_seam.py
  suite: atv-heldout.yaml
  scenario: frame weld cracked
  category: part
  failed: A_inspect_welds
  at: 50
  makespan_in_situ: 1296.6
  why: tech_X re-welds the frame seam at the repair cell (180 s) and grinds it flush (40 s); the weld inspection is redone
- file: misc_wait_for_forklift_at_A.py
  suite: atv-heldout.yaml
  scenario: pallet in the scanner field at A
  category: misc
  failed: A_mark_datums
  at: 38
  makespan_in_situ: 1092.0
  why: "arm_A1 holds for about two minutes until the pallet is moved (120 s), then marks the datums again (6 s)"
- file: misc_fetch_calibrated_nut_runner.py
  suite: atv-heldout.yaml
  scenario: nut runner calibration expired
  category: misc
  failed: E_fasten_arm_left
  at: 318
  makespan_in_situ: 1084.0
  why: tech_E fetches the calibrated spare nut runner (90 s) and torques the left A-arm bolts again with it (12 s)
- file: misc_key_in_engine_serial.py
  suite: atv-heldout.yaml
  scenario: engine serial does not scan
  category: misc
  failed: B_insert_engine
  at: 95
  makespan_in_situ: 1026.0
  why: "tech_X keys the engine serial in at the station B terminal (30 s), then arm_B1 carries on with the insert (12 s)"
- file: misc_clean_oil_at_G.py
  suite: atv-heldout.yaml
  scenario: oil on the floor at G
  category: misc
  failed: G_fasten_front_calipers
  at: 454
  makespan_in_situ: 1109.0
  why: tech_X spreads absorbent and wipes the floor (120 s) before arm_G1 fastens the front calipers again (8 s)
- file: misc_push_cart_from_aisle.py
  suite: atv-heldout.yaml
  scenario: parts cart blocks the platform
  category: misc
  failed: K_agv_transfer
  at: 735
  makespan_in_situ: 1004.0
  why: tech_K pushes the cart out of the aisle (20 s) while the platform waits as long; the trip is then completed in the redo
- file: misc_wait_for_electrician_at_I.py
  suite: atv-heldout.yaml
  scenario: lamp out above station I
  category: misc
  failed: I_route_harness
  at: 600
  makespan_in_situ: 1313.0
  why: "tech_I waits five minutes for the electrician (300 s), then routes the harness again (30 s)"
- file: misc_everyone_out_for_alarm.py
  suite: atv-heldout.yaml
  scenario: fire alarm test
  category: misc
  failed: I_connect_lights
  at: 640
  makespan_in_situ: 1581.0
  why: all eight humans leave until 1240 s (ten minutes) and come back; the robots get no new work
