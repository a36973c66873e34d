# contingency.name: "frame clamp half closed"
# contingency.category: task
# contingency.failed: "A_clamp_frame"
# contingency.agent: "arm_A1"
# contingency.description: "the fixture clamp at the rear left corner of the frame did not close all the way"
def recovery_frame_clamp_half_closed():
    toolset.add_node(planning_node, "recovery-frame_clamp_half_closed", "sequential")
    toolset.add_node("recovery-frame_clamp_half_closed", "recovery-open_clamp_frame", "atomic", agent="arm_A1", duration=2)
    toolset.add_node("recovery-frame_clamp_half_closed", "recovery-reattempt_clamp_frame", "atomic", agent="arm_A1", duration=4)
