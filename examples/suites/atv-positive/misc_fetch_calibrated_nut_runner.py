# contingency.name: "nut runner calibration expired"
# contingency.category: misc
# contingency.failed: "E_fasten_arm_left"
# contingency.agent: "tech_E"
# contingency.description: "the calibration sticker of the station E nut runner expired yesterday and quality will not accept its torques"
def recovery_nut_runner_calibration_expired():
    toolset.add_node(planning_node, "recovery-nut_runner_calibration_expired", "sequential")
    toolset.add_node("recovery-nut_runner_calibration_expired", "recovery-fetch_nut_runner_for_fasten_arm_left", "atomic", agent="tech_E", duration=90)
    toolset.add_node("recovery-nut_runner_calibration_expired", "recovery-fasten_front_suspension_arm_left", "atomic", agent="tech_E", duration=12)
