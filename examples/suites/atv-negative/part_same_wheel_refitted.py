# contingency.name: "wheel fr defective"
# contingency.category: part
# contingency.failed: "J_fasten_wheel_fr"
# contingency.agent: "arm_J1"
# contingency.part: "wheel_fr"
# contingency.description: "the front right tyre has a cut in its sidewall"
def recovery_wheel_fr_defective():
    toolset.add_node(planning_node, "recovery-wheel_fr_defective", "sequential")
    toolset.add_node("recovery-wheel_fr_defective", "recovery-remove_wheel_fr", "atomic", agent="arm_J1", duration=6)
    toolset.add_node("recovery-wheel_fr_defective", "recovery-refit_same_wheel_fr", "atomic", agent="arm_J1", duration=6)
