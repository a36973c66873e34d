# contingency.name: "rear left tyre soft"
# contingency.category: part
# contingency.failed: "J_fasten_wheel_rl"
# contingency.agent: "arm_J2"
# contingency.part: "wheel_rl"
# contingency.description: "the rear left tyre is soft; the valve core leaks"
def recovery_rear_left_tyre_soft():
    toolset.add_node(planning_node, "recovery-rear_left_tyre_soft", "sequential")
    toolset.add_node("recovery-rear_left_tyre_soft", "recovery-remove_wheel_rl", "atomic", agent="arm_J2", duration=6)
    toolset.add_node("recovery-rear_left_tyre_soft", "recovery-replace_wheel_rl", "atomic", agent="arm_J2", duration=6)
