# contingency.name: "seat torn"
# contingency.category: part
# contingency.failed: "K_place_seat"
# contingency.agent: "arm_K1"
# contingency.part: "seat"
# contingency.description: "the seat cover is torn at its seam"
def recovery_seat_torn():
    toolset.add_node(planning_node, "recovery-seat_torn", "sequential")
    toolset.add_node("recovery-seat_torn", "recovery-remove_handlebar", "atomic", agent="tech_X", duration=8)
    toolset.add_node("recovery-seat_torn", "recovery-replace_handlebar", "atomic", agent="tech_X", duration=12)
