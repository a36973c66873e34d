# contingency.name: "seat clip not engaged"
# contingency.category: task
# contingency.failed: "K_fasten_seat"
# contingency.agent: "tech_K"
# contingency.description: "the seat latch does not engage after fastening"
def recovery_seat_clip_not_engaged():
    toolset.add_node(planning_node, "recovery-seat_clip_not_engaged", "sequential")
    toolset.add_node("recovery-seat_clip_not_engaged", "recovery-fasten_seat_latch", "atomic", agent="tech_L", duration=7)
