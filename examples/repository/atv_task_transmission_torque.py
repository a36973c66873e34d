# A transmission bolt does not reach its torque: loosen, check the threads, fasten with new bolts.
# repository.cell: atv_line
# repository.source: seed
# contingency.name: "transmission bolt torque not reached"
# contingency.category: task
# contingency.failed: "C_fasten_transmission"
# contingency.agent: "tech_C"
# contingency.part: "transmission"
# contingency.description: "the torque wrench stops short of the specified torque on one bolt"
def recovery_transmission_torque():
    toolset.add_node(planning_node, "recovery-transmission_torque", "sequential")
    toolset.add_node("recovery-transmission_torque", "recovery-loosen_transmission_bolts", "atomic", agent="tech_C", duration=6)
    toolset.add_node("recovery-transmission_torque", "recovery-inspect_bolt_threads", "atomic", agent="tech_C", duration=5)
    toolset.add_node("recovery-transmission_torque", "recovery-fasten_new_bolts", "atomic", agent="tech_C", duration=15)
