# contingency.name: "VIN label unreadable"
# contingency.category: misc
# contingency.failed: "L_label_vin"
# contingency.agent: "tech_L"
# contingency.description: "the scanner cannot read the VIN label: the print is smudged"
def recovery_vin_label_unreadable():
    toolset.add_node(planning_node, "recovery-vin_label_unreadable", "sequential")
    toolset.add_node("recovery-vin_label_unreadable", "recovery-scan_vin_label", "atomic", agent="tech_L", duration=1)
