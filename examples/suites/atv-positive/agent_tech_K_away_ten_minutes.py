# contingency.name: "tech_K at first aid"
# contingency.category: agent
# contingency.failed: "K_attach_brake_levers"
# contingency.agent: "tech_K"
# contingency.description: "the operator at station K cut his finger on a lever bracket and has gone to first aid"
def recovery_tech_k_at_first_aid():
    toolset.set_agent_state("tech_K", "unavailable", until=1360)
    toolset.add_agent_model("K_attach_brake_levers", "tech_X", 13)
    toolset.add_agent_model("K_fasten_handlebar", "tech_X", 14)
    toolset.add_agent_model("K_fasten_seat", "arm_K1", 9)
