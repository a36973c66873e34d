# contingency.name: "engine oil underfilled"
# contingency.category: task
# contingency.failed: "B_fill_engine_oil"
# contingency.agent: "arm_B2"
# contingency.description: "the oil level is below the mark after filling"
def recovery_engine_oil_underfilled():
    toolset.add_node(planning_node, "recovery-engine_oil_underfilled", "sequential")
    toolset.add_node("recovery-engine_oil_underfilled", "recovery-fill_engine_oil", "atomic", agent="arm_K1", duration=0.1)
