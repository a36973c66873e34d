# contingency.name: "engine serial does not scan"
# contingency.category: misc
# contingency.failed: "B_insert_engine"
# contingency.agent: "arm_B1"
# contingency.description: "the barcode of the engine serial number will not scan, and traceability blocks the insert"
def recovery_engine_serial_does_not_scan():
    toolset.add_node(planning_node, "recovery-engine_serial_does_not_scan", "sequential")
    toolset.add_node("recovery-engine_serial_does_not_scan", "recovery-enter_engine_serial_by_hand", "atomic", agent="tech_X", duration=30)
    toolset.add_node("recovery-engine_serial_does_not_scan", "recovery-reattempt_insert_engine", "atomic", agent="arm_B1", duration=12)
