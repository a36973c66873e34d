# Recoveries for the two contingencies; mend adds the shared disassembly and the reassembly.
def recovery_engine_leak():
    toolset.add_node(planning_node, "recovery-engine_leak", "sequential")
    toolset.add_node("recovery-engine_leak", "recovery-locate_leak", "atomic", agent='tech_X', duration=10)
    toolset.add_node("recovery-engine_leak", "recovery-replace_crankcase_gasket", "atomic", agent='tech_X', duration=25)
    toolset.add_node("recovery-engine_leak", "recovery-test_engine_pressure", "atomic", agent='tech_X', duration=8)

def recovery_cracked_upper_cover():
    toolset.add_node(planning_node, "recovery-cracked_upper_cover", "sequential")
    toolset.add_node("recovery-cracked_upper_cover", "recovery-scrap_cracked_cover", "atomic", agent='tech_X', duration=5)
    toolset.add_node("recovery-cracked_upper_cover", "recovery-fetch_new_cover", "atomic", agent='tech_X', duration=20)
