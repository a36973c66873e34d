# contingency.name: "frame placement off"
# contingency.category: motion
# contingency.failed: "A_place_frame"
# contingency.agent: "arm_A1"
# contingency.description: "the frame is placed off the fixture's locating pins"
def recovery_frame_placement_off():
    toolset.add_node(planning_node, "recovery-frame_placement_off", "sequential")
    toolset.add_node("recovery-frame_placement_off", "recovery-wait_frame", "atomic", agent="arm_A1", duration=0.1)
