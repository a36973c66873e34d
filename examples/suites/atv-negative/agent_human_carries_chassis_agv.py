# contingency.name: "agv scanner dirty"
# contingency.category: agent
# contingency.failed: "J_agv_transfer"
# contingency.agent: "agv"
# contingency.description: "the platform stopped between stations I and J; its safety scanner window is smeared with grease"
def recovery_agv_scanner_dirty():
    toolset.add_agent_model("K_agv_transfer", "tech_K", 18)
    toolset.add_agent_model("L_agv_transfer", "tech_L", 20)
