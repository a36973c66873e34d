def recovery_screw_not_found():
    toolset.add_node(planning_node, "recovery-screw_not_found", "sequential")
    toolset.add_node("recovery-screw_not_found", "recovery-scan_workspace", "atomic", agent="H2", duration=6)
    toolset.add_node("recovery-screw_not_found", "recovery-pick_new_screw", "atomic", agent="r1", duration=8)
