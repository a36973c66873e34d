# contingency.name: "fire alarm test"
# contingency.category: misc
# contingency.failed: "I_connect_lights"
# contingency.agent: "tech_I"
# contingency.description: "the scheduled fire alarm test sounds and the people on the line have to assemble outside"
def recovery_fire_alarm_test():
    toolset.set_agent_state("tech_A", "unavailable", until=1240)
    toolset.set_agent_state("tech_C", "unavailable", until=1240)
    toolset.set_agent_state("tech_E", "unavailable", until=1240)
    toolset.set_agent_state("tech_H", "unavailable", until=1240)
    toolset.set_agent_state("tech_I", "unavailable", until=1240)
    toolset.set_agent_state("tech_K", "unavailable", until=1240)
    toolset.set_agent_state("tech_L", "unavailable", until=1240)
    toolset.set_agent_state("tech_X", "unavailable", until=1240)
