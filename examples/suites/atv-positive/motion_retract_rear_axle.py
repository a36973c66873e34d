# contingency.name: "rear axle sprocket catches"
# contingency.category: motion
# contingency.failed: "C_insert_rear_axle"
# contingency.agent: "arm_C1"
# contingency.description: "the sprocket of the rear axle catches on the frame cross tube during insertion and arm_C1 stops on force"
def recovery_rear_axle_sprocket_catches():
    toolset.add_node(planning_node, "recovery-rear_axle_sprocket_catches", "sequential")
    toolset.add_node("recovery-rear_axle_sprocket_catches", "recovery-move_away_insert_rear_axle", "atomic", agent="arm_C1", duration=3)
    toolset.add_node("recovery-rear_axle_sprocket_catches", "recovery-reattempt_insert_rear_axle", "atomic", agent="arm_C1", duration=14)
