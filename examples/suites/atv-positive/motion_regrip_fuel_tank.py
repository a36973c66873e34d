# contingency.name: "fuel tank slipped in gripper"
# contingency.category: motion
# contingency.failed: "H_pick_fuel_tank"
# contingency.agent: "arm_H1"
# contingency.description: "the fuel tank slipped in the gripper during the pick and now hangs at an angle"
def recovery_fuel_tank_slipped_in_gripper():
    toolset.add_node(planning_node, "recovery-fuel_tank_slipped_in_gripper", "sequential")
    toolset.add_node("recovery-fuel_tank_slipped_in_gripper", "recovery-move_away_pick_fuel_tank_to_rack", "atomic", agent="arm_H1", duration=5)
    toolset.add_node("recovery-fuel_tank_slipped_in_gripper", "recovery-reattempt_pick_fuel_tank", "atomic", agent="arm_H1", duration=7)
