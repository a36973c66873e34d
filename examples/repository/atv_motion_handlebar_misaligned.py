# The handlebar will not seat: the arm backs off, the technician aligns it by hand, the arm mounts it again.
# repository.cell: atv_line
# repository.source: seed
# contingency.name: "handlebar misaligned"
# contingency.category: motion
# contingency.failed: "K_mount_handlebar"
# contingency.agent: "arm_K1"
# contingency.description: "the handlebar clamp does not line up with the steering column"
def recovery_handlebar_misaligned():
    toolset.add_node(planning_node, "recovery-handlebar_misaligned", "sequential")
    toolset.add_node("recovery-handlebar_misaligned", "recovery-move_away_handlebar", "atomic", agent="arm_K1", duration=3)
    toolset.add_node("recovery-handlebar_misaligned", "recovery-align_handlebar", "atomic", agent="tech_K", duration=8)
    toolset.add_node("recovery-handlebar_misaligned", "recovery-reattempt_handlebar_mount", "atomic", agent="arm_K1", duration=10)
