# contingency.name: "steering column collision"
# contingency.category: motion
# contingency.failed: "F_insert_steering_column"
# contingency.agent: "arm_F1"
# contingency.description: "the steering column hits the frame tube on insertion"
def recovery_steering_column_collision():
    toolset.add_node(planning_node, "recovery-steering_column_collision", "sequential")
    toolset.add_node("recovery-steering_column_collision", "recovery-move_away_steering", "atomic", agent="arm_F1", duration=3)
    toolset.add_node("recovery-steering_column_collision", "recovery-retry_connect_tie_rods", "atomic", agent="arm_F1", duration=14)
