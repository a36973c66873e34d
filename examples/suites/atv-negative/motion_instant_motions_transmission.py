# contingency.name: "transmission insertion blocked"
# contingency.category: motion
# contingency.failed: "C_insert_transmission"
# contingency.agent: "arm_C1"
# contingency.description: "arm_C1 stops on a contact force while inserting the transmission"
def recovery_transmission_insertion_blocked():
    toolset.add_node(planning_node, "recovery-transmission_insertion_blocked", "sequential")
    toolset.add_node("recovery-transmission_insertion_blocked", "recovery-move_away_transmission", "atomic", agent="arm_C1", duration=0.1)
    toolset.add_node("recovery-transmission_insertion_blocked", "recovery-retry_insert_transmission", "atomic", agent="arm_C1", duration=0.1)
