# Recovery for the engine leak on the project's ATV line; mend adds the disassembly and reassembly.
def recovery_engine_leak():
    toolset.add_node(planning_node, "recovery-engine_leak", "sequential")
    toolset.add_node("recovery-engine_leak", "recovery-locate_leak", "atomic", agent='tech_X', duration=10)
    toolset.add_node("recovery-engine_leak", "recovery-replace_crankcase_gasket", "atomic", agent='tech_X', duration=25)
    toolset.add_node("recovery-engine_leak", "recovery-test_engine_pressure", "atomic", agent='tech_X', duration=8)
