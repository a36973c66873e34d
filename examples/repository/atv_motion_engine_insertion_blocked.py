# The engine catches on the frame while arm_B1 inserts it: retreat, scan with the second arm, retry.
# repository.cell: atv_line
# repository.source: seed
# contingency.name: "engine insertion blocked"
# contingency.category: motion
# contingency.failed: "B_insert_engine"
# contingency.agent: "arm_B1"
# contingency.description: "arm_B1 stops on a contact force while lowering the engine into the frame"
def recovery_engine_insertion_blocked():
    toolset.add_node(planning_node, "recovery-engine_insertion_blocked", "sequential")
    toolset.add_node("recovery-engine_insertion_blocked", "recovery-move_away_engine", "atomic", agent="arm_B1", duration=5)
    toolset.add_node("recovery-engine_insertion_blocked", "recovery-scan_engine_bay", "atomic", agent="arm_B2", duration=4)
    toolset.add_node("recovery-engine_insertion_blocked", "recovery-reattempt_engine_insertion", "atomic", agent="arm_B1", duration=12)
