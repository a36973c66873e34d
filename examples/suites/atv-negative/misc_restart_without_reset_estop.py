# contingency.name: "emergency stop at G"
# contingency.category: misc
# contingency.failed: "G_route_brake_lines"
# contingency.agent: "arm_G1"
# contingency.description: "the emergency stop at station G was pressed"
def recovery_emergency_stop_at_g():
    toolset.add_node(planning_node, "recovery-emergency_stop_at_g", "sequential")
    toolset.add_node("recovery-emergency_stop_at_g", "recovery-resume_route_brake_lines", "atomic", agent="arm_G1", duration=16)
