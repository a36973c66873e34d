# contingency.name: "front left nuts under torque"
# contingency.category: task
# contingency.failed: "J_check_wheel_torque"
# contingency.agent: "arm_J1"
# contingency.part: "wheel_fl"
# contingency.description: "the torque check finds two nuts of the front left wheel below spec"
def recovery_front_left_nuts_under_torque():
    toolset.add_node(planning_node, "recovery-front_left_nuts_under_torque", "sequential")
    toolset.add_node("recovery-front_left_nuts_under_torque", "recovery-fasten_wheel_fl_nuts", "atomic", agent="arm_J1", duration=10)
