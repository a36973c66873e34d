# contingency.name: "light curtain tripped"
# contingency.category: misc
# contingency.failed: "J_fasten_wheel_fl"
# contingency.agent: "arm_J1"
# contingency.description: "someone reached through the light curtain at station J"
def recovery_light_curtain_tripped():
    toolset.add_node(planning_node, "recovery-light_curtain_tripped", "sequential")
    toolset.add_node("recovery-light_curtain_tripped", "recovery-hold_for_reset", "atomic", agent="arm_J1", duration=0.1)
    toolset.add_node("recovery-light_curtain_tripped", "recovery-retry_fasten_wheel_fl", "atomic", agent="arm_J1", duration=10)
