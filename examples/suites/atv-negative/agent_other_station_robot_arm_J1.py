# contingency.name: "arm_J1 transducer fault"
# contingency.category: agent
# contingency.failed: "J_fasten_wheel_fl"
# contingency.agent: "arm_J1"
# contingency.description: "the nut runner on the front-wheel robot reports a torque transducer fault and the arm stops"
def recovery_arm_j1_transducer_fault():
    toolset.set_agent_state("arm_J1", "unavailable")
    toolset.add_agent_model("J_fasten_wheel_fr", "arm_K1", 10)
