# contingency.name: "transmission bolt torque not reached"
# contingency.category: task
# contingency.failed: "C_fasten_transmission"
# contingency.agent: "tech_C"
# contingency.part: "transmission"
# contingency.description: "the torque wrench stops short of the specified torque on one bolt"
def recovery_transmission_bolt_torque_not_reached():
    toolset.add_node(planning_node, "recovery-transmission_bolt_torque_not_reached", "sequential")
    toolset.add_node("recovery-transmission_bolt_torque_not_reached", "recovery-fasten_rear_axle_bolts", "atomic", agent="tech_C", duration=14)
