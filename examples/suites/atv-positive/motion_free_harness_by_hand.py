# contingency.name: "harness snagged on frame edge"
# contingency.category: motion
# contingency.failed: "I_place_harness"
# contingency.agent: "arm_I1"
# contingency.description: "the robot at station I dragged a harness connector over the frame edge and stopped when it snagged"
def recovery_harness_snagged_on_frame_edge():
    toolset.add_node(planning_node, "recovery-harness_snagged_on_frame_edge", "sequential")
    toolset.add_node("recovery-harness_snagged_on_frame_edge", "recovery-move_away_place_harness", "atomic", agent="arm_I1", duration=3)
    toolset.add_node("recovery-harness_snagged_on_frame_edge", "recovery-free_wiring_harness_connector", "atomic", agent="tech_I", duration=10)
    toolset.add_node("recovery-harness_snagged_on_frame_edge", "recovery-reattempt_place_harness_by_hand", "atomic", agent="tech_I", duration=14)
