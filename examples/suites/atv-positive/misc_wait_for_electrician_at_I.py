# contingency.name: "lamp out above station I"
# contingency.category: misc
# contingency.failed: "I_route_harness"
# contingency.agent: "tech_I"
# contingency.description: "the overhead lamp above station I went out; the technician cannot see the clip positions"
def recovery_lamp_out_above_station_i():
    toolset.add_node(planning_node, "recovery-lamp_out_above_station_i", "sequential")
    toolset.add_node("recovery-lamp_out_above_station_i", "recovery-wait_for_electrician_route_harness", "atomic", agent="tech_I", duration=300)
    toolset.add_node("recovery-lamp_out_above_station_i", "recovery-reattempt_route_harness", "atomic", agent="tech_I", duration=30)
