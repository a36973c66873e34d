# contingency.name: "transmission leak"
# contingency.category: part
# contingency.failed: "C_connect_drive_chain"
# contingency.agent: "tech_C"
# contingency.part: "transmission"
# contingency.description: "oil seeps from the transmission case"
def recovery_transmission_leak():
    toolset.add_node(planning_node, "recovery-transmission_leak", "sequential")
    toolset.add_node("recovery-transmission_leak", "recovery-remove_drive_chain", "atomic", agent="tech_C", duration=12)
    toolset.add_node("recovery-transmission_leak", "recovery-replace_drive_chain", "atomic", agent="tech_C", duration=18)
