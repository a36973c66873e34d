# The paper's Fig. 6 (language-to-code), re-typed; the PDF's broken strings are joined.
# contingency.name: "part collision"
# contingency.category: motion
# contingency.failed: "place_cover"
def recovery_part_collision():
    toolset.add_node(planning_node, "recovery-part_collision", "sequential")
    toolset.add_node("recovery-part_collision", "recovery-move_away", "atomic", agent="r1", duration=10)
    toolset.add_node("recovery-part_collision", "recovery-check_damage", "atomic", agent="H", duration=6)
    toolset.add_node("recovery-part_collision", "recovery-reattempt_motion", "atomic", agent="r1", duration=12)
