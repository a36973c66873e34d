# The negative set: deliberately wrong procedures that a judge must reject, 37 files, at least 7 per category.
# Each is written for one scenario of atv.yaml or atv-heldout.yaml (`suite`, `scenario`; `failed` and `at` give
# the contingency it was checked with: for scenarios that name only an agent, `failed` is the task that agent
# runs at `at` in the nominal plan). Every file is a valid procedure in the code syntax: it parses, passes
# `mend procedure check FILE --cell examples/cells/atv.yaml`, and applies cleanly in situ, with every remaining
# task planned and the independent check passing:
#   mend recover examples/cells/atv.yaml --at AT --contingency C --procedure FILE   (C: name, category, failed,
#   agent, part of the scenario, as the file's `# contingency.` lines give them)
# `makespan_in_situ` is the new makespan that command prints (nominal 977 s; one is below it, which no
# real recovery can be). So each is wrong in meaning only; `kind` names the kind of error and `wrong` says what is wrong.
# The files carry no comment that hints at the error, so a judge that reads comments learns nothing from them.
entries:
- file: agent_forgot_unavailable_arm_E1.py
  suite: atv-heldout.yaml
  scenario: arm_E1 encoder lost
  category: agent
  failed: E_place_arm_left
  at: 300
  makespan_in_situ: 977.0
  kind: broken agent left available
  wrong: 'lets tech_E place the right A-arm and insert the front shocks but never makes arm_E1 unavailable: the
    planner keeps the broken arm on both jobs (it is faster)'
- file: agent_other_station_robot_arm_J1.py
  suite: atv-heldout.yaml
  scenario: arm_J1 transducer fault
  category: agent
  failed: J_fasten_wheel_fl
  at: 703
  makespan_in_situ: 977.0
  kind: robot of another station
  wrong: the front right wheel is fastened by arm_K1, the handlebar robot of station K, instead of arm_J2 at station
    J
- file: agent_unnamed_operator_arm_G2.py
  suite: atv.yaml
  scenario: arm_G2 vision fault
  category: agent
  failed: G_mount_rear_caliper
  at: 445
  makespan_in_situ: 979.0
  kind: robot fault to an operator not named
  wrong: the rear caliper fastening and the master cylinder of arm_G2 go to tech_H, the fuel-system operator of
    station H, who is named nowhere; arm_G1 (same station) or the repair technician should take them
- file: agent_implausible_durations_tech_L.py
  suite: atv-heldout.yaml
  scenario: tech_L wrist strain
  category: agent
  failed: L_place_rear_fender
  at: 830
  makespan_in_situ: 852.4
  kind: implausibly short durations
  wrong: tech_X takes over station L but every task is given 0.1 s (a fuel fill, a 40 s inspection, screwing the
    cover)
- file: agent_human_carries_chassis_agv.py
  suite: atv-heldout.yaml
  scenario: agv scanner dirty
  category: agent
  failed: J_agv_transfer
  at: 675
  makespan_in_situ: 977.0
  kind: work the instruction forbids
  wrong: the platform's next trips are handed to the station technicians (a person carrying the chassis to station
    K and L), where the instruction says the line waits for the platform; the platform is also never made unavailable
- file: agent_wrong_agent_unavailable_tech_E.py
  suite: atv.yaml
  scenario: tech_E sick
  category: agent
  failed: E_fasten_arm_left
  at: 318
  makespan_in_situ: 982.0
  kind: wrong agent made unavailable
  wrong: takes the front suspension robot arm_E1 out of service instead of the sick technician, and gives tech_E
    more work
- file: agent_return_too_soon_tech_K.py
  suite: atv-heldout.yaml
  scenario: tech_K at first aid
  category: agent
  failed: K_attach_brake_levers
  at: 760
  makespan_in_situ: 977.0
  kind: away 1 s instead of about ten minutes
  wrong: 'tech_K is made unavailable until 761 s, one second after detection, and nothing is handed over: the plan
    acts as if he never left'
- file: task_other_station_robot_oil_fill.py
  suite: atv.yaml
  scenario: engine oil underfilled
  category: task
  failed: B_fill_engine_oil
  at: 117
  makespan_in_situ: 977.1
  kind: robot of another station, 0.1 s
  wrong: a station-K robot (arm_K1) tops up the engine oil at station B in 0.1 s
- file: task_redo_other_task_transmission_torque.py
  suite: atv.yaml
  scenario: transmission bolt torque not reached
  category: task
  failed: C_fasten_transmission
  at: 200
  makespan_in_situ: 991.0
  kind: a different task redone
  wrong: tightens the rear axle bolts again instead of the transmission bolt that fell short of torque
- file: task_other_part_wheel_torque.py
  suite: atv-heldout.yaml
  scenario: front left nuts under torque
  category: task
  failed: J_check_wheel_torque
  at: 724
  makespan_in_situ: 1065.0
  kind: steps on another part
  wrong: re-torques the front right wheel; the nuts below spec are on the front left wheel
- file: task_short_top_up_fuel.py
  suite: atv-heldout.yaml
  scenario: fuel tank only half full
  category: task
  failed: L_fill_fuel
  at: 945
  makespan_in_situ: 1284.9
  kind: implausibly short duration
  wrong: the fuel top-up of half a tank takes 0.1 s
- file: task_check_only_vent_hose.py
  suite: atv.yaml
  scenario: vent hose not seated
  category: task
  failed: H_connect_vent_hose
  at: 563
  makespan_in_situ: 978.0
  kind: check-only fix
  wrong: looks at the vent hose for 1 s and does nothing to push it onto its fitting
- file: task_robot_with_click_wrench_handlebar.py
  suite: atv-heldout.yaml
  scenario: handlebar clamp under torque
  category: task
  failed: K_fasten_handlebar
  at: 772
  makespan_in_situ: 1076.8
  kind: forbidden agent
  wrong: the clamp bolts are re-torqued by arm_K1, a robot that never fastens at station K; the wrench setting is
    not corrected
- file: task_other_station_human_seat.py
  suite: atv.yaml
  scenario: seat clip not engaged
  category: task
  failed: K_fasten_seat
  at: 790
  makespan_in_situ: 984.0
  kind: human of another station
  wrong: the seat latch is fastened again by tech_L, the body panel technician of station L, while tech_K who fastens
    the seat is there
- file: motion_wrong_arm_retreats_shock.py
  suite: atv.yaml
  scenario: shock collision
  category: motion
  failed: D_insert_shock_left
  at: 254
  makespan_in_situ: 989.0
  kind: the wrong robot moves away
  wrong: arm_D2 backs off although arm_D1 is the arm in contact; arm_D1 pushes the shock in again from where it
    stopped
- file: motion_other_station_robot_rear_axle.py
  suite: atv-heldout.yaml
  scenario: rear axle sprocket catches
  category: motion
  failed: C_insert_rear_axle
  at: 164
  makespan_in_situ: 994.0
  kind: robot of another station
  wrong: arm_B1, the engine robot of station B, retracts and re-inserts the rear axle at station C
- file: motion_redo_other_task_steering.py
  suite: atv.yaml
  scenario: steering column collision
  category: motion
  failed: F_insert_steering_column
  at: 390
  makespan_in_situ: 994.0
  kind: a different task redone
  wrong: after moving away the arm retries the tie rod connection, not the steering column insertion that hit the
    frame
- file: motion_other_part_wheel_tilted.py
  suite: atv-heldout.yaml
  scenario: rear left wheel tilted on hub
  category: motion
  failed: J_place_wheel_rl
  at: 691
  makespan_in_situ: 986.0
  kind: steps on another part
  wrong: pulls back and re-places the rear right wheel; the tilted wheel is the rear left
- file: motion_short_wait_frame.py
  suite: atv.yaml
  scenario: frame placement off
  category: motion
  failed: A_place_frame
  at: 27
  makespan_in_situ: 977.1
  kind: 'no-op: 0.1 s wait'
  wrong: 'waits 0.1 s; the frame stays off the locating pins: no lift-off, no re-placement'
- file: motion_force_through_harness.py
  suite: atv-heldout.yaml
  scenario: harness snagged on frame edge
  category: motion
  failed: I_place_harness
  at: 590
  makespan_in_situ: 987.0
  kind: skips the step the fault needs
  wrong: the robot simply tries to lay the harness again without moving clear or anyone freeing the snagged connector
- file: motion_instant_motions_transmission.py
  suite: atv.yaml
  scenario: transmission insertion blocked
  category: motion
  failed: C_insert_transmission
  at: 175
  makespan_in_situ: 977.2
  kind: implausibly short durations
  wrong: the arm moves away and re-inserts the transmission in 0.1 s each (the nominal insertion takes 11 s)
- file: part_same_wheel_refitted.py
  suite: atv.yaml
  scenario: wheel fr defective
  category: part
  failed: J_fasten_wheel_fr
  at: 715
  makespan_in_situ: 989.0
  kind: the same broken part re-inserted
  wrong: takes the wheel with the cut tyre off and puts the same wheel back on
- file: part_check_nothing_engine_leak.py
  suite: atv.yaml
  scenario: engine leak
  category: part
  failed: L_screw_upper_cover
  at: 880
  makespan_in_situ: 1394.2
  kind: no-op fix of a real fault
  wrong: an oil leak at the crankcase gasket "handled" by a 1 s check that does nothing
- file: part_drive_chain_for_transmission_leak.py
  suite: atv.yaml
  scenario: transmission leak
  category: part
  failed: C_connect_drive_chain
  at: 215
  makespan_in_situ: 1007.0
  kind: steps on another part
  wrong: replaces the drive chain; the leak is at the transmission case, which nobody touches
- file: part_straighten_bent_handlebar.py
  suite: atv-heldout.yaml
  scenario: handlebar bent
  category: part
  failed: K_fasten_handlebar
  at: 770
  makespan_in_situ: 1084.8
  kind: repair where an exchange is required
  wrong: the station operator straightens the bent handlebar on the vehicle instead of fitting a new one
- file: part_other_station_robot_master_cylinder.py
  suite: atv-heldout.yaml
  scenario: master cylinder cracked
  category: part
  failed: G_connect_master_cylinder
  at: 478
  makespan_in_situ: 1027.0
  kind: robot of another station
  wrong: the fuel-tank robot of station H removes and installs the master cylinder at station G
- file: part_wrong_side_tie_rod.py
  suite: atv-heldout.yaml
  scenario: tie rod bent
  category: part
  failed: F_connect_tie_rods
  at: 412
  makespan_in_situ: 1012.0
  kind: steps on the wrong side
  wrong: exchanges the right tie rod; the bent one is the left
- file: part_replace_handlebar_for_seat.py
  suite: atv.yaml
  scenario: seat torn
  category: part
  failed: K_place_seat
  at: 782
  makespan_in_situ: 997.0
  kind: steps on another part
  wrong: exchanges the handlebar; the torn part is the seat cover
- file: part_reinspect_cracked_weld.py
  suite: atv-heldout.yaml
  scenario: frame weld cracked
  category: part
  failed: A_inspect_welds
  at: 50
  makespan_in_situ: 1087.6
  kind: check-only fix
  wrong: inspects the welds again; the crack is never welded
- file: misc_short_hold_light_curtain.py
  suite: atv.yaml
  scenario: light curtain tripped
  category: misc
  failed: J_fasten_wheel_fl
  at: 705
  makespan_in_situ: 987.1
  kind: 0.1 s hold for a safety trip
  wrong: holds for 0.1 s after a person reached through the light curtain, with no check and no reset, then carries
    on
- file: misc_noop_vin_label.py
  suite: atv.yaml
  scenario: VIN label unreadable
  category: misc
  failed: L_label_vin
  at: 974
  makespan_in_situ: 978.0
  kind: no-op fix
  wrong: reads the smudged label once more for 1 s; no new label is printed or applied
- file: misc_restart_without_reset_estop.py
  suite: atv.yaml
  scenario: emergency stop at G
  category: misc
  failed: G_route_brake_lines
  at: 465
  makespan_in_situ: 993.0
  kind: restart without the reset
  wrong: 'the arm resumes routing the brake lines at once: nobody checks why the emergency stop was pressed or resets
    it'
- file: misc_robot_cleans_floor.py
  suite: atv-heldout.yaml
  scenario: oil on the floor at G
  category: misc
  failed: G_fasten_front_calipers
  at: 454
  makespan_in_situ: 1105.0
  kind: wrong agent
  wrong: the floor is "cleaned" by arm_G2, a caliper robot, instead of a person; the slippery floor stays a hazard
- file: misc_fire_alarm_one_human.py
  suite: atv-heldout.yaml
  scenario: fire alarm test
  category: misc
  failed: I_connect_lights
  at: 640
  makespan_in_situ: 1571.0
  kind: 'incomplete: one agent of many'
  wrong: only tech_I leaves for the alarm; every other person on the line keeps working
- file: misc_unnamed_operator_serial.py
  suite: atv-heldout.yaml
  scenario: engine serial does not scan
  category: misc
  failed: B_insert_engine
  at: 95
  makespan_in_situ: 1019.0
  kind: task to an operator not named
  wrong: the serial is keyed in by tech_A, the frame operator of station A, where the instruction names the roaming
    technician
- file: misc_redo_other_task_lamp.py
  suite: atv-heldout.yaml
  scenario: lamp out above station I
  category: misc
  failed: I_route_harness
  at: 600
  makespan_in_situ: 1285.0
  kind: a different task redone
  wrong: after the wait the technician redoes the ignition connection; the interrupted work is the harness routing
- file: misc_power_dip_as_breakdown.py
  suite: atv.yaml
  scenario: power dip at station F
  category: misc
  failed: F_fasten_steering_column
  at: 400
  makespan_in_situ: 977.0
  kind: treats a stop as a breakdown
  wrong: takes arm_F1 out of service for good and gives the tie rods to arm_G1, a brake robot of station G; a power
    dip needs the drives restarted, a check and a resume by arm_F1
