# contingency.name: "arm_E1 encoder lost"
# contingency.category: agent
# contingency.failed: "E_place_arm_left"
# contingency.agent: "arm_E1"
# contingency.description: "arm_E1 lost its wrist encoder position and halted with the left A-arm still in the gripper"
def recovery_arm_e1_encoder_lost():
    toolset.set_agent_state("arm_E1", "unavailable")
    toolset.add_agent_model("E_place_arm_left", "tech_E", 11)
    toolset.add_agent_model("E_place_arm_right", "tech_E", 11)
    toolset.add_agent_model("E_insert_front_shocks", "tech_E", 15)
