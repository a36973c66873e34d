# contingency.name: "front shock bolt spinning"
# contingency.category: task
# contingency.failed: "E_fasten_front_shocks"
# contingency.agent: "tech_E"
# contingency.part: "front_suspension"
# contingency.description: "the upper bolt of the right front shock spins freely; the nut behind the bracket was not held"
def recovery_front_shock_bolt_spinning():
    toolset.add_node(planning_node, "recovery-front_shock_bolt_spinning", "sequential")
    toolset.add_node("recovery-front_shock_bolt_spinning", "recovery-fasten_front_suspension_shock_bolts", "atomic", agent="tech_E", duration=20)
