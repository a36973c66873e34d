# contingency.name: "engine leak"
# contingency.category: part
# contingency.failed: "L_screw_upper_cover"
# contingency.agent: "tech_L"
# contingency.part: "engine"
# contingency.description: "oil drips from the engine crankcase gasket onto the skid plate"
def recovery_engine_leak():
    toolset.add_node(planning_node, "recovery-engine_leak", "sequential")
    toolset.add_node("recovery-engine_leak", "recovery-check_nothing", "atomic", agent="tech_L", duration=1)
