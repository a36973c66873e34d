# Oil under the engine: at the contingency cell the technician finds the leak and replaces the gasket
# (mend derives the removal and refitting of what covers the engine).
# repository.cell: atv_line
# repository.source: seed
# contingency.name: "engine leak"
# contingency.category: part
# contingency.failed: "L_screw_upper_cover"
# contingency.agent: "tech_L"
# contingency.part: "engine"
# contingency.description: "oil drips from the engine crankcase gasket onto the skid plate"
def recovery_engine_leak():
    toolset.add_node(planning_node, "recovery-engine_leak", "sequential")
    toolset.add_node("recovery-engine_leak", "recovery-locate_leak", "atomic", agent="tech_X", duration=10)
    toolset.add_node("recovery-engine_leak", "recovery-replace_crankcase_gasket", "atomic", agent="tech_X", duration=25)
    toolset.add_node("recovery-engine_leak", "recovery-test_engine_pressure", "atomic", agent="tech_X", duration=8)
