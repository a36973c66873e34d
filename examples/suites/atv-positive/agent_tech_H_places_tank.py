# contingency.name: "arm_H1 safety circuit fault"
# contingency.category: agent
# contingency.failed: "H_place_fuel_tank"
# contingency.agent: "arm_H1"
# contingency.description: "the fuel-tank robot froze halfway through placing the tank; its pendant shows a safety-circuit error that will not reset"
def recovery_arm_h1_safety_circuit_fault():
    toolset.set_agent_state("arm_H1", "unavailable")
    toolset.add_agent_model("H_place_fuel_tank", "tech_H", 14)
