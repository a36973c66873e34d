# The paper's handling of the engine leak, attached where the contingency manager put its planning node.
# These are the paper's α's own tasks as the authors stored them (revert to normal operation, then notify
# the monitor); mend derives the undo (trip, unscrews, cover off) and the redo (trip back, cover re-fit).
def recovery_engine_leak():
    toolset.add_node(planning_node, "recovery-engine_leak", "sequential")
    toolset.add_node("recovery-engine_leak", "recovery-revert_to_normal_operation", "atomic", agent='m1', duration=6)
    toolset.add_node("recovery-engine_leak", "recovery-notify_monitor_for_completion", "atomic", agent='A_r1', duration=6)
