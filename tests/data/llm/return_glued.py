def recovery_screw_not_found():
    toolset.add_node(planning_node, "recovery-screw_not_found", "sequential")
    toolset.add_node("recovery-screw_not_found", "recovery-pick_new_screw", "atomic", agent="r1", duration=8)
    return recovery_screw_not_founddef recovery_screw_not_found_alt():
    toolset.add_node(planning_node, "recovery-screw_not_found_alt", "sequential")
    toolset.add_node("recovery-screw_not_found_alt", "recovery-scan_workspace", "atomic", agent="H", duration=6)
    return
