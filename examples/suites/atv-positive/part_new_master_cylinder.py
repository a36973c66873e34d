# contingency.name: "master cylinder cracked"
# contingency.category: part
# contingency.failed: "G_connect_master_cylinder"
# contingency.agent: "arm_G2"
# contingency.part: "brake_system"
# contingency.description: "brake fluid seeps from a hairline crack in the master cylinder reservoir"
def recovery_master_cylinder_cracked():
    toolset.add_node(planning_node, "recovery-master_cylinder_cracked", "sequential")
    toolset.add_node("recovery-master_cylinder_cracked", "recovery-remove_brake_system_master_cylinder", "atomic", agent="tech_X", duration=20)
    toolset.add_node("recovery-master_cylinder_cracked", "recovery-install_brake_system_master_cylinder", "atomic", agent="tech_X", duration=30)
