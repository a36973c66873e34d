def recovery_screw_not_found():
    toolset.add_node(planning_node, "recovery-screw_not_found", "sequential")
    toolset.add_node("recovery-screw_not_found", "recovery-scan_workspace", "atomic", agent="H", dur
