# contingency.name: "vent hose not seated"
# contingency.category: task
# contingency.failed: "H_connect_vent_hose"
# contingency.agent: "tech_H"
# contingency.description: "the vent hose is not pushed fully onto its fitting"
def recovery_vent_hose_not_seated():
    toolset.add_node(planning_node, "recovery-vent_hose_not_seated", "sequential")
    toolset.add_node("recovery-vent_hose_not_seated", "recovery-check_vent_hose", "atomic", agent="tech_H", duration=1)
