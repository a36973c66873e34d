ATV_shorted_battery:
  contingency: {category: part, failed: "insert_battery"}
  policy:
    id: recovery-shorted_battery
    type: sequential
    children:
      - id: move_to_contingency_cell_for_undo
        type: atomic
        agent: ['m1']
        duration: 20
      - id: recovery-shorted_battery_undo
        type: atomic
        agent: ['contingency_H']   # a comment
        position: 0
  agent_states:
    - {agent: r1, state: unavailable, until: 50}
