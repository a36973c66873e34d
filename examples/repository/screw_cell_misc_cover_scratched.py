# The final inspection finds a scratch: the human cleans the surface and inspects again.
# repository.cell: screw_cell
# repository.source: seed
# contingency.name: "cover scratched"
# contingency.category: misc
# contingency.failed: "inspect_cover"
# contingency.agent: "H"
# contingency.description: "a scratch on the cover surface is seen during the final inspection"
def recovery_cover_scratched():
    toolset.add_node(planning_node, "recovery-cover_scratched", "sequential")
    toolset.add_node("recovery-cover_scratched", "recovery-clean_cover_surface", "atomic", agent="H", duration=20)
    toolset.add_node("recovery-cover_scratched", "recovery-inspect_cover_again", "atomic", agent="H", duration=10)
