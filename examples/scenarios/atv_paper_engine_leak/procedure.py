# Recovery for the engine leak, attached where the contingency manager put its handling node.
# mend derives the disassembly (cover off at the contingency cell) and the reassembly itself.
def recovery_engine_leak():
    toolset.add_node(planning_node, "recovery-engine_leak", "sequential")
    toolset.add_node("recovery-engine_leak", "recovery-locate_engine_leak", "atomic", agent='contingency_H', duration=8)
    toolset.add_node("recovery-engine_leak", "recovery-replace_engine_gasket", "atomic", agent='contingency_H', duration=16)
    toolset.add_node("recovery-engine_leak", "recovery-check_engine_seal", "atomic", agent='contingency_H', duration=6)
