# contingency.name: "right A-arm casting crack"
# contingency.category: part
# contingency.failed: "E_fasten_arm_right"
# contingency.agent: "tech_E"
# contingency.part: "front_suspension"
# contingency.description: "a casting crack shows next to the bushing of the right A-arm"
def recovery_right_a_arm_casting_crack():
    toolset.add_node(planning_node, "recovery-right_a_arm_casting_crack", "sequential")
    toolset.add_node("recovery-right_a_arm_casting_crack", "recovery-remove_front_suspension_right_arm_bolts", "atomic", agent="tech_E", duration=8)
    toolset.add_node("recovery-right_a_arm_casting_crack", "recovery-remove_front_suspension_right_arm", "atomic", agent="arm_E1", duration=6)
    toolset.add_node("recovery-right_a_arm_casting_crack", "recovery-replace_front_suspension_right_arm", "atomic", agent="arm_E1", duration=8)
    toolset.add_node("recovery-right_a_arm_casting_crack", "recovery-fasten_front_suspension_right_arm", "atomic", agent="tech_E", duration=12)
