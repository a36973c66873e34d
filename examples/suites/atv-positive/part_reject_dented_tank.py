# contingency.name: "fuel tank dented"
# contingency.category: part
# contingency.failed: "H_place_fuel_tank"
# contingency.agent: "arm_H1"
# contingency.part: "fuel_tank"
# contingency.description: "the fuel tank has a dent on its underside, probably from the pallet"
def recovery_fuel_tank_dented():
    toolset.add_node(planning_node, "recovery-fuel_tank_dented", "sequential")
    toolset.add_node("recovery-fuel_tank_dented", "recovery-remove_fuel_tank", "atomic", agent="arm_H1", duration=7)
    toolset.add_node("recovery-fuel_tank_dented", "recovery-discard_fuel_tank_to_reject_cart", "atomic", agent="arm_H1", duration=5)
