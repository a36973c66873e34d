# A cracked vent hose is found while connecting it: the technician replaces the hose on the spot.
# repository.cell: atv_line
# repository.source: seed
# contingency.name: "vent hose cracked"
# contingency.category: part
# contingency.failed: "H_connect_vent_hose"
# contingency.agent: "tech_H"
# contingency.part: "fuel_tank"
# contingency.description: "the fuel tank vent hose has a crack near its fitting"
def recovery_vent_hose_cracked():
    toolset.add_node(planning_node, "recovery-vent_hose_cracked", "sequential")
    toolset.add_node("recovery-vent_hose_cracked", "recovery-remove_vent_hose", "atomic", agent="tech_H", duration=5)
    toolset.add_node("recovery-vent_hose_cracked", "recovery-install_new_vent_hose", "atomic", agent="tech_H", duration=9)
    toolset.add_node("recovery-vent_hose_cracked", "recovery-inspect_hose_fitting", "atomic", agent="tech_H", duration=4)
