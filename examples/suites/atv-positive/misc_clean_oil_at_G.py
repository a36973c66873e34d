# contingency.name: "oil on the floor at G"
# contingency.category: misc
# contingency.failed: "G_fasten_front_calipers"
# contingency.agent: "arm_G1"
# contingency.description: "a hydraulic hose of the fixture at station G drips oil and the floor in the robot zone is slippery"
def recovery_oil_on_the_floor_at_g():
    toolset.add_node(planning_node, "recovery-oil_on_the_floor_at_g", "sequential")
    toolset.add_node("recovery-oil_on_the_floor_at_g", "recovery-clean_floor_for_fasten_front_calipers", "atomic", agent="tech_X", duration=120)
    toolset.add_node("recovery-oil_on_the_floor_at_g", "recovery-reattempt_fasten_front_calipers", "atomic", agent="arm_G1", duration=8)
