# The platform's battery is low: it goes to charge and the last station's technician pushes the chassis.
# repository.cell: atv_line
# repository.source: seed
# contingency.name: "agv battery low"
# contingency.category: agent
# contingency.failed: "L_agv_transfer"
# contingency.agent: "agv"
# contingency.description: "the mobile platform reports a low battery and drives to its charger"
def recovery_agv_battery_low():
    toolset.set_agent_state("agv", "unavailable")
    toolset.add_agent_model("L_agv_transfer", "tech_L", 45)
    toolset.add_agent_model("L_agv_to_exit", "tech_L", 30)
