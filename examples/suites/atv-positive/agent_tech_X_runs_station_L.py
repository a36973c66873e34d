# contingency.name: "tech_L wrist strain"
# contingency.category: agent
# contingency.failed: "L_place_rear_fender"
# contingency.agent: "tech_L"
# contingency.description: "the body-panel technician strained his wrist lifting the rear fender and is out for the rest of the shift"
def recovery_tech_l_wrist_strain():
    toolset.set_agent_state("tech_L", "unavailable")
    toolset.add_agent_model("L_place_rear_fender", "tech_X", 14)
    toolset.add_agent_model("L_screw_front_fender", "tech_X", 12)
    toolset.add_agent_model("L_screw_rear_fender", "tech_X", 12)
    toolset.add_agent_model("L_place_upper_cover", "tech_X", 14)
    toolset.add_agent_model("L_screw_upper_cover", "tech_X", 12)
    toolset.add_agent_model("L_inspect_fasteners", "tech_X", 40)
    toolset.add_agent_model("L_fill_fuel", "tech_X", 25)
    toolset.add_agent_model("L_test_lights", "tech_X", 8)
    toolset.add_agent_model("L_test_brakes", "tech_X", 10)
    toolset.add_agent_model("L_label_vin", "tech_X", 5)
