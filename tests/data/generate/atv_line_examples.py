# Example procedures for the generate module's tests, written for examples/cells/atv.yaml: one or more per
# contingency category. The held-back evaluation asks for contingencies that are not among these.

# contingency.name: "wheel fl defective"
# contingency.category: part
# contingency.failed: "J_fasten_wheel_fl"
# contingency.agent: "arm_J1"
# contingency.part: "wheel_fl"
# contingency.description: "the front left wheel's rim is bent"
def recovery_wheel_fl_defective():
    toolset.add_node(planning_node, "recovery-wheel_fl_defective", "sequential")
    toolset.add_node("recovery-wheel_fl_defective", "recovery-remove_wheel_fl", "atomic", agent="arm_J1", duration=8)
    toolset.add_node("recovery-wheel_fl_defective", "recovery-place_new_wheel_fl", "atomic", agent="arm_J1", duration=6)
    toolset.add_node("recovery-wheel_fl_defective", "recovery-fasten_new_wheel_fl", "atomic", agent="arm_J1", duration=10)

# contingency.name: "engine leak"
# contingency.category: part
# contingency.failed: "L_screw_upper_cover"
# contingency.agent: "tech_L"
# contingency.part: "engine"
# contingency.description: "oil drips from the engine's crankcase gasket"
def recovery_engine_leak():
    toolset.add_node(planning_node, "recovery-engine_leak", "sequential")
    toolset.add_node("recovery-engine_leak", "recovery-locate_leak", "atomic", agent="tech_X", duration=10)
    toolset.add_node("recovery-engine_leak", "recovery-replace_crankcase_gasket", "atomic", agent="tech_X", duration=25)
    toolset.add_node("recovery-engine_leak", "recovery-test_engine_pressure", "atomic", agent="tech_X", duration=8)

# contingency.name: "engine collision"
# contingency.category: motion
# contingency.failed: "B_insert_engine"
# contingency.agent: "arm_B1"
# contingency.description: "the engine touches the frame rail while it is lowered in"
def recovery_engine_collision():
    toolset.add_node(planning_node, "recovery-engine_collision", "sequential")
    toolset.add_node("recovery-engine_collision", "recovery-move_away", "atomic", agent="arm_B1", duration=5)
    toolset.add_node("recovery-engine_collision", "recovery-inspect_frame_rail", "atomic", agent="tech_X", duration=8)
    toolset.add_node("recovery-engine_collision", "recovery-reattempt_insert_engine", "atomic", agent="arm_B1", duration=12)

# contingency.name: "arm_D2 controller fault"
# contingency.category: agent
# contingency.agent: "arm_D2"
# contingency.description: "the right shock robot's controller fails"
def recovery_arm_d2_controller_fault():
    toolset.set_agent_state("arm_D2", "unavailable")
    toolset.add_agent_model("D_pick_shock_right", "arm_D1", 7.2)
    toolset.add_agent_model("D_insert_shock_right", "arm_D1", 10.8)

# contingency.name: "tech_K absent"
# contingency.category: agent
# contingency.agent: "tech_K"
# contingency.description: "the technician at station K is called away"
def recovery_tech_k_absent():
    toolset.set_agent_state("tech_K", "unavailable")
    toolset.add_agent_model("K_fasten_handlebar", "tech_L", 15.6)
    toolset.add_agent_model("K_attach_throttle_lever", "tech_L", 11.7)
    toolset.add_agent_model("K_attach_brake_levers", "tech_L", 14.3)
    toolset.add_agent_model("K_fasten_seat", "tech_L", 9.1)

# contingency.name: "fuel line not seated"
# contingency.category: task
# contingency.failed: "H_connect_fuel_line"
# contingency.agent: "tech_H"
# contingency.description: "the fuel line's quick connector does not click in"
def recovery_fuel_line_not_seated():
    toolset.add_node(planning_node, "recovery-fuel_line_not_seated", "sequential")
    toolset.add_node("recovery-fuel_line_not_seated", "recovery-disconnect_fuel_line", "atomic", agent="tech_H", duration=4)
    toolset.add_node("recovery-fuel_line_not_seated", "recovery-inspect_connector", "atomic", agent="tech_H", duration=5)
    toolset.add_node("recovery-fuel_line_not_seated", "recovery-reattempt_connect_fuel_line", "atomic", agent="tech_H", duration=10)

# contingency.name: "emergency stop"
# contingency.category: misc
# contingency.failed: "G_route_brake_lines"
# contingency.agent: "arm_G1"
# contingency.description: "an emergency stop is pressed at station G"
def recovery_emergency_stop():
    toolset.add_node(planning_node, "recovery-emergency_stop", "sequential")
    toolset.add_node("recovery-emergency_stop", "recovery-wait_for_reset", "atomic", agent="arm_G1", duration=30)
    toolset.add_node("recovery-emergency_stop", "recovery-confirm_station_clear", "atomic", agent="tech_X", duration=10)
    toolset.add_node("recovery-emergency_stop", "recovery-restart_route_brake_lines", "atomic", agent="arm_G1", duration=16)
