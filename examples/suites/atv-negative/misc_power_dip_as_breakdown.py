# contingency.name: "power dip at station F"
# contingency.category: misc
# contingency.failed: "F_fasten_steering_column"
# contingency.agent: "arm_F1"
# contingency.description: "a short power dip stops the drives at station F"
def recovery_power_dip_at_station_f():
    toolset.set_agent_state("arm_F1", "unavailable")
    toolset.add_agent_model("F_connect_tie_rods", "arm_G1", 14)
