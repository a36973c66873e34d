# contingency.name: "pallet in the scanner field at A"
# contingency.category: misc
# contingency.failed: "A_mark_datums"
# contingency.agent: "arm_A1"
# contingency.description: "a forklift left a pallet inside the area scanner field at station A and arm_A1 halted"
def recovery_pallet_in_the_scanner_field_at_a():
    toolset.add_node(planning_node, "recovery-pallet_in_the_scanner_field_at_a", "sequential")
    toolset.add_node("recovery-pallet_in_the_scanner_field_at_a", "recovery-wait_for_pallet_mark_datums", "atomic", agent="arm_A1", duration=120)
    toolset.add_node("recovery-pallet_in_the_scanner_field_at_a", "recovery-reattempt_mark_datums", "atomic", agent="arm_A1", duration=6)
