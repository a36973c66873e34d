# A dented rim: the arm takes the wheel off, the platform fetches a spare (only humans and mobile platforms
# move parts between places), and the arm places the spare.
# repository.cell: atv_line
# repository.source: seed
# contingency.name: "wheel rim dented"
# contingency.category: part
# contingency.failed: "J_fasten_wheel_fl"
# contingency.agent: "arm_J1"
# contingency.part: "wheel_fl"
# contingency.description: "the front left rim is dented and the wheel nuts do not seat"
def recovery_wheel_rim_dented():
    toolset.add_node(planning_node, "recovery-wheel_rim_dented", "sequential")
    toolset.add_node("recovery-wheel_rim_dented", "recovery-remove_wheel_fl", "atomic", agent="arm_J1", duration=6)
    toolset.add_node("recovery-wheel_rim_dented", "recovery-fetch_spare_wheel", "atomic", agent="agv", duration=30)
    toolset.add_node("recovery-wheel_rim_dented", "recovery-place_spare_wheel", "atomic", agent="arm_J1", duration=6)
