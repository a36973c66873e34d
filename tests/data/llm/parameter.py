def recovery_screw_not_found(agent):
    toolset.add_node(planning_node, "recovery-screw_not_found", "sequential")
    toolset.add_node("recovery-screw_not_found", "recovery-pick_new_screw", "atomic", agent=agent, duration=8)
