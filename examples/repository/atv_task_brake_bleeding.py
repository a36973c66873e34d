# Air is left in the brake lines after bleeding: check the lines, then bleed again.
# repository.cell: atv_line
# repository.source: seed
# contingency.name: "air in brake lines"
# contingency.category: task
# contingency.failed: "G_bleed_brakes"
# contingency.agent: "arm_G2"
# contingency.part: "brake_system"
# contingency.description: "the brake pedal stays soft after bleeding: air is left in the lines"
def recovery_brake_bleeding():
    toolset.add_node(planning_node, "recovery-brake_bleeding", "sequential")
    toolset.add_node("recovery-brake_bleeding", "recovery-check_brake_line_fittings", "atomic", agent="arm_G1", duration=6)
    toolset.add_node("recovery-brake_bleeding", "recovery-retry_brake_bleeding", "atomic", agent="arm_G2", duration=14)
