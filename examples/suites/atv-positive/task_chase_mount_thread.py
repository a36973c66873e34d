# contingency.name: "engine mount bolt cross-threaded"
# contingency.category: task
# contingency.failed: "B_fasten_mount_left"
# contingency.agent: "arm_B2"
# contingency.part: "engine"
# contingency.description: "the left engine mount bolt went in cross-threaded and stalled the nut runner"
def recovery_engine_mount_bolt_cross_threaded():
    toolset.add_node(planning_node, "recovery-engine_mount_bolt_cross_threaded", "sequential")
    toolset.add_node("recovery-engine_mount_bolt_cross_threaded", "recovery-remove_mount_left_bolt", "atomic", agent="arm_B2", duration=4)
    toolset.add_node("recovery-engine_mount_bolt_cross_threaded", "recovery-repair_engine_mount_thread", "atomic", agent="tech_X", duration=30)
    toolset.add_node("recovery-engine_mount_bolt_cross_threaded", "recovery-fasten_mount_left_new_bolt", "atomic", agent="arm_B2", duration=6)
