# Example procedures for the generate module's tests, written for examples/procedures/screw_cell.yaml: one or
# more per contingency category. The held-back evaluation (tests/unit/generate_evaluation_test.cpp) asks for
# contingencies that are not among these.

# contingency.name: "screw not found"
# contingency.category: part
# contingency.failed: "insert_screw1"
# contingency.description: "the robot finds no screw at the feeder"
def recovery_screw_not_found():
    toolset.add_node(planning_node, "recovery-screw_not_found", "sequential")
    toolset.add_node("recovery-screw_not_found", "recovery-search_screw", "sequential")
    toolset.add_node("recovery-search_screw", "recovery-scan_workspace", "atomic", agent="H", duration=6)
    toolset.add_node("recovery-search_screw", "recovery-notify_monitor", "atomic", agent="H", duration=6)
    toolset.add_node("recovery-screw_not_found", "recovery-pick_new_screw", "atomic", agent="r1", duration=8)

# contingency.name: "cover cracked"
# contingency.category: part
# contingency.failed: "place_cover"
# contingency.description: "a crack is seen in the cover after placing it"
def recovery_cover_cracked():
    toolset.add_node(planning_node, "recovery-cover_cracked", "sequential")
    toolset.add_node("recovery-cover_cracked", "recovery-inspect_cover_crack", "atomic", agent="H", duration=5)
    toolset.add_node("recovery-cover_cracked", "recovery-remove_cracked_cover", "atomic", agent="H", duration=7)
    toolset.add_node("recovery-cover_cracked", "recovery-place_new_cover", "atomic", agent="r1", duration=6)

# contingency.name: "part collision"
# contingency.category: motion
# contingency.failed: "place_cover"
# contingency.description: "the cover hits the plate while the robot places it"
def recovery_part_collision():
    toolset.add_node(planning_node, "recovery-part_collision", "sequential")
    toolset.add_node("recovery-part_collision", "recovery-move_away", "atomic", agent="r1", duration=10)
    toolset.add_node("recovery-part_collision", "recovery-check_damage", "atomic", agent="H", duration=6)
    toolset.add_node("recovery-part_collision", "recovery-reattempt_motion", "atomic", agent="r1", duration=12)

# contingency.name: "r2 motor fault"
# contingency.category: agent
# contingency.agent: "r2"
# contingency.description: "the screwing robot stops with a motor fault"
def recovery_r2_motor_fault():
    toolset.set_agent_state("r2", "unavailable")
    toolset.add_agent_model("screw_screw1", "H", 12)

# contingency.name: "screw not tightened"
# contingency.category: task
# contingency.failed: "screw_screw1"
# contingency.agent: "r2"
# contingency.description: "the screw stops short of its torque"
def recovery_screw_not_tightened():
    toolset.add_node(planning_node, "recovery-screw_not_tightened", "sequential")
    toolset.add_node("recovery-screw_not_tightened", "recovery-check_screw_torque", "atomic", agent="H", duration=5)
    toolset.add_node("recovery-screw_not_tightened", "recovery-retry_screw_screw1", "atomic", agent="r2", duration=7)

# contingency.name: "workspace intrusion"
# contingency.category: misc
# contingency.failed: "place_cover"
# contingency.agent: "r1"
# contingency.description: "a person steps into the robot's workspace"
def recovery_workspace_intrusion():
    toolset.add_node(planning_node, "recovery-workspace_intrusion", "sequential")
    toolset.add_node("recovery-workspace_intrusion", "recovery-wait_for_clearance", "atomic", agent="r1", duration=15)
    toolset.add_node("recovery-workspace_intrusion", "recovery-confirm_workspace_clear", "atomic", agent="H", duration=4)
    toolset.add_node("recovery-workspace_intrusion", "recovery-restart_place_cover", "atomic", agent="r1", duration=6)
