# contingency.name: "tech_C called to the office"
# contingency.category: agent
# contingency.failed: "C_fasten_rear_axle"
# contingency.agent: "tech_C"
# contingency.description: "the drive-train operator was called to the supervisor's office in the middle of the axle bolts"
def recovery_tech_c_called_to_the_office():
    toolset.set_agent_state("tech_C", "unavailable", until=485)
    toolset.add_agent_model("C_fasten_rear_axle", "arm_C1", 16)
    toolset.add_agent_model("C_connect_drive_chain", "tech_X", 20)
