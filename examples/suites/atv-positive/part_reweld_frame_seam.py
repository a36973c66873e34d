# contingency.name: "frame weld cracked"
# contingency.category: part
# contingency.failed: "A_inspect_welds"
# contingency.agent: "tech_A"
# contingency.part: "frame"
# contingency.description: "the weld inspection finds a crack in the seam of the front cross member"
def recovery_frame_weld_cracked():
    toolset.add_node(planning_node, "recovery-frame_weld_cracked", "sequential")
    toolset.add_node("recovery-frame_weld_cracked", "recovery-weld_frame_cross_member_seam", "atomic", agent="tech_X", duration=180)
    toolset.add_node("recovery-frame_weld_cracked", "recovery-grind_frame_seam_flush", "atomic", agent="tech_X", duration=40)
