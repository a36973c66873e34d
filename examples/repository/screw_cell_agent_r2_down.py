# r2 stops answering: it is taken out of the plan and the human takes over its screwing task.
# repository.cell: screw_cell
# repository.source: seed
# contingency.name: "r2 does not respond"
# contingency.category: agent
# contingency.failed: "screw_screw1"
# contingency.agent: "r2"
# contingency.description: "the controller of r2 reports a motor fault and the arm is stopped"
def recovery_r2_not_responding():
    toolset.set_agent_state("r2", "unavailable")
    toolset.add_agent_model("screw_screw1", "H", 12)
