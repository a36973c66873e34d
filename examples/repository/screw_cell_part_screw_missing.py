# The screw feeder ran empty: the human refills it and the robot picks a new screw.
# repository.cell: screw_cell
# repository.source: seed
# contingency.name: "screw missing from the feeder"
# contingency.category: part
# contingency.failed: "insert_screw1"
# contingency.agent: "r1"
# contingency.description: "r1 reaches into the screw feeder and finds it empty"
def recovery_screw_missing():
    toolset.add_node(planning_node, "recovery-screw_missing", "sequential")
    toolset.add_node("recovery-screw_missing", "recovery-refill_screw_feeder", "atomic", agent="H", duration=15)
    toolset.add_node("recovery-screw_missing", "recovery-pick_new_screw", "atomic", agent="r1", duration=6)
