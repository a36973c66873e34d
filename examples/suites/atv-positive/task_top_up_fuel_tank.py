# contingency.name: "fuel tank only half full"
# contingency.category: task
# contingency.failed: "L_fill_fuel"
# contingency.agent: "tech_L"
# contingency.part: "fuel_tank"
# contingency.description: "the filling nozzle clicked off early and the gauge reads half full"
def recovery_fuel_tank_only_half_full():
    toolset.add_node(planning_node, "recovery-fuel_tank_only_half_full", "sequential")
    toolset.add_node("recovery-fuel_tank_only_half_full", "recovery-fill_fuel_tank_to_mark", "atomic", agent="tech_L", duration=15)
