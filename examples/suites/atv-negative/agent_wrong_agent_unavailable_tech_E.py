# contingency.name: "tech_E sick"
# contingency.category: agent
# contingency.failed: "E_fasten_arm_left"
# contingency.agent: "tech_E"
# contingency.description: "the technician at station E feels unwell and goes home"
def recovery_tech_e_sick():
    toolset.set_agent_state("arm_E1", "unavailable")
    toolset.add_agent_model("E_insert_front_shocks", "tech_E", 15)
