# The drive-train arm fails: it leaves the plan and the station's technician takes over its tasks.
# repository.cell: atv_line
# repository.source: seed
# contingency.name: "arm_C1 gripper fault"
# contingency.category: agent
# contingency.failed: "C_insert_transmission"
# contingency.agent: "arm_C1"
# contingency.description: "the gripper of arm_C1 does not close and the arm stops"
def recovery_arm_C1_fault():
    toolset.set_agent_state("arm_C1", "unavailable")
    toolset.add_agent_model("C_insert_transmission", "tech_C", 16)
    toolset.add_agent_model("C_pick_rear_axle", "tech_C", 10)
    toolset.add_agent_model("C_insert_rear_axle", "tech_C", 13)
