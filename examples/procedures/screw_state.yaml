# The cell at t = 31 s: the plate came, the cover is on, the screw was not found when inserting it.
now: 31
tasks:
  bring_plate: {status: done, agent: m1, start: 0, end: 20}
  place_cover: {status: done, agent: r1, start: 20, end: 26}
  insert_screw1: {status: failed, agent: r1, start: 26, end: 31}
unavailable: []
