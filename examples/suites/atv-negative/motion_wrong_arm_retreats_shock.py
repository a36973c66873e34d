# contingency.name: "shock collision"
# contingency.category: motion
# contingency.failed: "D_insert_shock_left"
# contingency.agent: "arm_D1"
# contingency.description: "the left shock touches the swing arm on insertion"
def recovery_shock_collision():
    toolset.add_node(planning_node, "recovery-shock_collision", "sequential")
    toolset.add_node("recovery-shock_collision", "recovery-move_away_arm_D2", "atomic", agent="arm_D2", duration=3)
    toolset.add_node("recovery-shock_collision", "recovery-retry_insert_shock_left", "atomic", agent="arm_D1", duration=9)
