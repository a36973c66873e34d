# contingency.name: "front shock eye misses bracket"
# contingency.category: motion
# contingency.failed: "E_insert_front_shocks"
# contingency.agent: "arm_E1"
# contingency.description: "the upper eye of the front shock misses its bracket by a few millimetres and the robot stops on contact"
def recovery_front_shock_eye_misses_bracket():
    toolset.add_node(planning_node, "recovery-front_shock_eye_misses_bracket", "sequential")
    toolset.add_node("recovery-front_shock_eye_misses_bracket", "recovery-move_away_insert_front_shocks", "atomic", agent="arm_E1", duration=4)
    toolset.add_node("recovery-front_shock_eye_misses_bracket", "recovery-align_front_suspension_shock_eye", "atomic", agent="tech_E", duration=6)
    toolset.add_node("recovery-front_shock_eye_misses_bracket", "recovery-reattempt_insert_front_shocks", "atomic", agent="arm_E1", duration=10)
