# contingency.name: "handlebar bent"
# contingency.category: part
# contingency.failed: "K_fasten_handlebar"
# contingency.agent: "tech_K"
# contingency.part: "handlebar"
# contingency.description: "the handlebar is bent on the right side; the grip end sits about 8 mm low"
def recovery_handlebar_bent():
    toolset.add_node(planning_node, "recovery-handlebar_bent", "sequential")
    toolset.add_node("recovery-handlebar_bent", "recovery-remove_handlebar", "atomic", agent="tech_X", duration=8)
    toolset.add_node("recovery-handlebar_bent", "recovery-replace_handlebar_from_stock", "atomic", agent="tech_X", duration=12)
