# contingency.name: "parts cart blocks the platform"
# contingency.category: misc
# contingency.failed: "K_agv_transfer"
# contingency.agent: "agv"
# contingency.description: "a parts cart left in the aisle blocks the platform's path to station K"
def recovery_parts_cart_blocks_the_platform():
    toolset.add_node(planning_node, "recovery-parts_cart_blocks_the_platform", "sequential")
    toolset.add_node("recovery-parts_cart_blocks_the_platform", "recovery-parts_cart_blocks_the_platform-2", "parallel")
    toolset.add_node("recovery-parts_cart_blocks_the_platform-2", "recovery-move_aside_cart_for_agv_transfer", "atomic", agent="tech_K", duration=20)
    toolset.add_node("recovery-parts_cart_blocks_the_platform-2", "recovery-wait_agv_transfer", "atomic", agent="agv", duration=20)
