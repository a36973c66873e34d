# contingency.name: "rear left wheel tilted on hub"
# contingency.category: motion
# contingency.failed: "J_place_wheel_rl"
# contingency.agent: "arm_J2"
# contingency.description: "the rear left wheel went onto the hub tilted and the robot's force limit tripped"
def recovery_rear_left_wheel_tilted_on_hub():
    toolset.add_node(planning_node, "recovery-rear_left_wheel_tilted_on_hub", "sequential")
    toolset.add_node("recovery-rear_left_wheel_tilted_on_hub", "recovery-move_away_place_wheel_rl", "atomic", agent="arm_J2", duration=3)
    toolset.add_node("recovery-rear_left_wheel_tilted_on_hub", "recovery-home_after_place_wheel_rl", "atomic", agent="arm_J2", duration=5)
    toolset.add_node("recovery-rear_left_wheel_tilted_on_hub", "recovery-reattempt_place_wheel_rl", "atomic", agent="arm_J2", duration=6)
