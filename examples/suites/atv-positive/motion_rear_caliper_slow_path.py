# contingency.name: "rear caliper hits the disc"
# contingency.category: motion
# contingency.failed: "G_mount_rear_caliper"
# contingency.agent: "arm_G2"
# contingency.description: "the rear caliper strikes the edge of the disc on its way in and arm_G2 stops"
def recovery_rear_caliper_hits_the_disc():
    toolset.add_node(planning_node, "recovery-rear_caliper_hits_the_disc", "sequential")
    toolset.add_node("recovery-rear_caliper_hits_the_disc", "recovery-move_away_mount_rear_caliper", "atomic", agent="arm_G2", duration=3)
    toolset.add_node("recovery-rear_caliper_hits_the_disc", "recovery-wait_mount_rear_caliper", "atomic", agent="arm_G2", duration=1)
    toolset.add_node("recovery-rear_caliper_hits_the_disc", "recovery-reattempt_mount_rear_caliper", "atomic", agent="arm_G2", duration=11)
