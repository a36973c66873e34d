# contingency.name: "handlebar clamp under torque"
# contingency.category: task
# contingency.failed: "K_fasten_handlebar"
# contingency.agent: "tech_K"
# contingency.part: "handlebar"
# contingency.description: "the click wrench was still on the seat setting, so the handlebar clamp bolts are under torque"
def recovery_handlebar_clamp_under_torque():
    toolset.add_node(planning_node, "recovery-handlebar_clamp_under_torque", "sequential")
    toolset.add_node("recovery-handlebar_clamp_under_torque", "recovery-adjust_wrench_fasten_handlebar", "atomic", agent="tech_K", duration=5)
    toolset.add_node("recovery-handlebar_clamp_under_torque", "recovery-fasten_handlebar_clamp_bolts", "atomic", agent="tech_K", duration=12)
