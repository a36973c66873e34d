# The cover hits the fixture while r1 places it: back off, let the human look, then try the motion again.
# repository.cell: screw_cell
# repository.source: seed
# contingency.name: "cover collides with the fixture"
# contingency.category: motion
# contingency.failed: "place_cover"
# contingency.agent: "r1"
# contingency.description: "the force sensor of r1 stops the arm when the cover touches the fixture edge"
def recovery_cover_collision():
    toolset.add_node(planning_node, "recovery-cover_collision", "sequential")
    toolset.add_node("recovery-cover_collision", "recovery-move_away_from_fixture", "atomic", agent="r1", duration=4)
    toolset.add_node("recovery-cover_collision", "recovery-inspect_cover_edge", "atomic", agent="H", duration=8)
    toolset.add_node("recovery-cover_collision", "recovery-reattempt_cover_placement", "atomic", agent="r1", duration=7)
