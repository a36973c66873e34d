# contingency.name: "frame weld cracked"
# contingency.category: part
# contingency.failed: "A_inspect_welds"
# contingency.agent: "tech_A"
# contingency.part: "frame"
# contingency.description: "the weld inspection finds a crack in the seam of the front cross member"
def recovery_frame_weld_cracked():
    toolset.add_node(planning_node, "recovery-frame_weld_cracked", "sequential")
    toolset.add_node("recovery-frame_weld_cracked", "recovery-inspect_welds_again", "atomic", agent="tech_A", duration=20)
