# The fastener inspection finds a fender screw missing: the technician drives one and checks again.
# repository.cell: atv_line
# repository.source: seed
# contingency.name: "fender screw missing at inspection"
# contingency.category: misc
# contingency.failed: "L_inspect_fasteners"
# contingency.agent: "tech_L"
# contingency.part: "body_panels"
# contingency.description: "one screw of the rear fender is missing at the final fastener inspection"
def recovery_fender_screw_missing():
    toolset.add_node(planning_node, "recovery-fender_screw_missing", "sequential")
    toolset.add_node("recovery-fender_screw_missing", "recovery-screw_rear_fender_screw", "atomic", agent="tech_L", duration=6)
    toolset.add_node("recovery-fender_screw_missing", "recovery-inspect_rear_fender", "atomic", agent="tech_L", duration=4)
