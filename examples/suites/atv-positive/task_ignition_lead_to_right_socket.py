# contingency.name: "ignition and starter plugs swapped"
# contingency.category: task
# contingency.failed: "I_connect_ignition"
# contingency.agent: "tech_I"
# contingency.part: "wiring_harness"
# contingency.description: "the ignition lead went onto the starter socket; the starter plug cannot go in"
def recovery_ignition_and_starter_plugs_swapped():
    toolset.add_node(planning_node, "recovery-ignition_and_starter_plugs_swapped", "sequential")
    toolset.add_node("recovery-ignition_and_starter_plugs_swapped", "recovery-remove_ignition_lead", "atomic", agent="tech_I", duration=3)
    toolset.add_node("recovery-ignition_and_starter_plugs_swapped", "recovery-connect_ignition_lead", "atomic", agent="tech_I", duration=8)
