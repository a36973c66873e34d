# contingency.name: "arm_G2 vision fault"
# contingency.category: agent
# contingency.failed: "G_mount_rear_caliper"
# contingency.agent: "arm_G2"
# contingency.description: "the camera of arm_G2 stops sending images"
def recovery_arm_g2_vision_fault():
    toolset.set_agent_state("arm_G2", "unavailable")
    toolset.add_agent_model("G_fasten_rear_caliper", "tech_H", 9)
    toolset.add_agent_model("G_connect_master_cylinder", "tech_H", 10)
