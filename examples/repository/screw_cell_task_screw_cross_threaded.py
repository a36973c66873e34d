# The screw went in crooked: take it out, check the thread, and drive a new one.
# repository.cell: screw_cell
# repository.source: seed
# contingency.name: "screw cross-threaded"
# contingency.category: task
# contingency.failed: "screw_screw1"
# contingency.agent: "r2"
# contingency.description: "the screwdriver of r2 reaches its torque limit before the screw is seated"
def recovery_screw_cross_threaded():
    toolset.add_node(planning_node, "recovery-screw_cross_threaded", "sequential")
    toolset.add_node("recovery-screw_cross_threaded", "recovery-unscrew_screw1", "atomic", agent="r2", duration=6)
    toolset.add_node("recovery-screw_cross_threaded", "recovery-inspect_thread", "atomic", agent="H", duration=8)
    toolset.add_node("recovery-screw_cross_threaded", "recovery-screw_new_screw", "atomic", agent="r2", duration=7)
