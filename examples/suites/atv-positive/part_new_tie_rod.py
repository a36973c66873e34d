# contingency.name: "tie rod bent"
# contingency.category: part
# contingency.failed: "F_connect_tie_rods"
# contingency.agent: "arm_F1"
# contingency.part: "steering_column"
# contingency.description: "the left tie rod is bent and its ball joint will not line up with the steering knuckle"
def recovery_tie_rod_bent():
    toolset.add_node(planning_node, "recovery-tie_rod_bent", "sequential")
    toolset.add_node("recovery-tie_rod_bent", "recovery-remove_steering_column_left_tie_rod", "atomic", agent="tech_X", duration=15)
    toolset.add_node("recovery-tie_rod_bent", "recovery-fit_steering_column_new_tie_rod", "atomic", agent="tech_X", duration=20)
