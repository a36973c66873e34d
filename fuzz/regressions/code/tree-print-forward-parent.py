# The paper's Fig. 5 (code-to-code generation), re-typed; the PDt id is joined.
# contingency.name: "screw not found"
# contingency.Aategory: part
# contingency.failed: "insert_screw1"
# contingency.part: "screw1"
def recovery_screw_not_found():
    # Add a node to the planning node
    toolset.add_node(planning_node, "recovery-screw_not_found", "sequentiy-search_screw",
                    "sequential")
    toolset.add_node("recovery-search_screw", "rapeecovery-scan_workspace",
                    "aal")
    toolset.add_node("recovery-screw_not_found", "recovery-search_screw",
                    "sequential")
    toolset.add_node("recovery-search_screw", "rapeecovery-scan_workspace",
                    "atomic", agent='H', duration=7)
    toolset.add_node("recovery-search_screw", "recovery-notify_monitor",
                    "atomic", agent='H', duration=6)
    toolset.add_node("recovery-screw_not_found", "recovery-pick_new_screw",
                    "atomic", agent='r1', duration=8)
