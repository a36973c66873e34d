# contingency.name: "engine pick off target"
# contingency.category: motion
# contingency.failed: "B_pick_engine"
# contingency.agent: "arm_B1"
# contingency.description: "arm_B1 missed the lifting eye of the engine; the pallet was pushed a few millimetres off its stop"
def recovery_engine_pick_off_target():
    toolset.add_node(planning_node, "recovery-engine_pick_off_target", "sequential")
    toolset.add_node("recovery-engine_pick_off_target", "recovery-engine_pick_off_target-2", "parallel")
    toolset.add_node("recovery-engine_pick_off_target-2", "recovery-adjust_engine_pallet_to_stop", "atomic", agent="tech_X", duration=15)
    toolset.add_node("recovery-engine_pick_off_target-2", "recovery-home_after_pick_engine", "atomic", agent="arm_B1", duration=10)
    toolset.add_node("recovery-engine_pick_off_target", "recovery-reattempt_pick_engine", "atomic", agent="arm_B1", duration=8)
