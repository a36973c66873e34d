# contingency.name: "agv scanner dirty"
# contingency.category: agent
# contingency.failed: "J_agv_transfer"
# contingency.agent: "agv"
# contingency.description: "the platform stopped between stations I and J; its safety scanner window is smeared with grease"
def recovery_agv_scanner_dirty():
    toolset.set_agent_state("agv", "unavailable", until=1575)
