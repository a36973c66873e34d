# contingency.name: "master cylinder cracked"
# contingency.category: part
# contingency.failed: "G_connect_master_cylinder"
# contingency.agent: "arm_G2"
# contingency.part: "brake_system"
# contingency.description: "brake fluid seeps from a hairline crack in the master cylinder reservoir"
def recovery_master_cylinder_cracked():
    toolset.add_node(planning_node, "recovery-master_cylinder_cracked", "sequential")
    toolset.add_node("recovery-master_cylinder_cracked", "recovery-remove_master_cylinder", "atomic", agent="arm_H1", duration=20)
    toolset.add_node("recovery-master_cylinder_cracked", "recovery-install_master_cylinder", "atomic", agent="arm_H1", duration=30)
