# VegetableCutting variations (paper Sec. V-E). The cutting (right) arm's motion changes; the left
# keeps holding the carrot: uni_r.
variations:
  thick_carrot:
    kind: object
    description: a carrot almost twice as thick; the nominal cuts stop 3 cm above the board
    changes: {carrot_half_height: 0.035}
    feedback:
      - this carrot is thicker, cut all the way through
      - you're not cutting through, go down to the board
      - push the knife further down, it's a thick one
      - the slices are still attached, cut deeper
      - go all the way down, this carrot is fat
    coordination: uni_r
    intent:
      kind: all
      of:
        - {kind: cuts, count: 2}
        - {kind: clear_of, object: board, points: [knife.edge], margin: 0.0}
    objective:
      coordination: uni_r
      rationale: the edge must reach the board at each cut
      terms:
        - {kind: reach, point: knife.edge, target: board.top, when: any, tolerance: 0.006, weight: 2.0}
        - {kind: keep_away, point: knife.edge, obstacle: board, margin: 0.002}
    adapted: {}
  thin_carrot:
    kind: object
    description: a thin carrot; the nominal cuts drive the knife 5 mm into the board
    changes: {carrot_half_height: 0.016}
    feedback:
      - it's a thin carrot, don't hit the board
      - stop at the board, you're cutting into it
      - not so deep, this one is thin
      - careful, the knife is going into the cutting board
      - lighter cuts, the carrot is thin
    coordination: uni_r
    intent:
      kind: all
      of:
        - {kind: cuts, count: 2}
        - {kind: clear_of, object: board, points: [knife.edge], margin: 0.0}
    objective:
      coordination: uni_r
      rationale: stop the edge just above the board
      terms:
        - {kind: keep_away, point: knife.edge, obstacle: board, margin: 0.002, weight: 2.0}
        - {kind: reach, point: knife.edge, target: board.top, when: any, tolerance: 0.006}
    adapted: {}
  short_carrot:
    kind: object
    description: a short carrot; the nominal cuts fall off its tip
    changes: {carrot_half_length: 0.07}
    feedback:
      - this carrot is short, keep both cuts on it
      - your second cut misses the carrot
      - cut closer together, it's a small carrot
      - both slices need to come from the carrot, it's shorter
      - stay on the carrot, it ends sooner
    coordination: uni_r
    intent: {kind: cuts, count: 2}
    objective:
      coordination: uni_r
      rationale: both cuts inside the shorter carrot
      terms:
        - {kind: stay_in_region, point: knife.edge, region: carrot.cuttable, when: all, weight: 2.0}
        - {kind: reach, point: knife.edge, target: board.top, when: any, tolerance: 0.006}
    adapted: {cuts: [-0.08, -0.097]}
  jar_beside:
    kind: environment
    description: a spice jar stands on the board beside the first cut
    changes:
      obstacles:
        - {name: jar, shape: cylinder, size: [0.015, 0.025], at: board.top, offset: [0.04, -0.02, 0.0], on_top: true, rgba: [0.3, 0.5, 0.2, 1.0]}
    feedback:
      - mind the jar, cut further from it
      - don't hit the spice jar, cut nearer the tip
      - the jar is in the way of the first cut
      - move the cuts down the carrot, away from the jar
      - careful with the jar next to the carrot
    coordination: uni_r
    intent:
      kind: all
      of:
        - {kind: clear_of, object: jar, margin: 0.003}
        - {kind: cuts, count: 2}
    objective:
      coordination: uni_r
      rationale: cut where the blade cannot reach the jar
      terms:
        - {kind: offset, point: knife.edge, direction: right, distance: 0.02, when: all, weight: 2.0}
        - {kind: keep_away, point: knife.edge, obstacle: jar, margin: 0.05}
        - {kind: reach, point: knife.edge, target: board.top, when: any, tolerance: 0.006}
    adapted: {cuts: [-0.1, -0.125]}
  second_carrot:
    kind: environment
    description: a second carrot lies right beside the first
    changes:
      obstacles:
        - {name: carrot2, shape: box, size: [0.015, 0.09, 0.02], at: board.top, offset: [0.04, 0.0, 0.0], on_top: true, rgba: [0.9, 0.45, 0.1, 1.0]}
    feedback:
      - don't cut the other carrot
      - there's another carrot next to it, keep the blade off it
      - shift the knife away from the second carrot
      - only cut the carrot I'm holding
      - the blade is touching the other carrot, move it over
    coordination: uni_r
    intent:
      kind: all
      of:
        - {kind: clear_of, object: carrot2, margin: 0.003}
        - {kind: cuts, count: 2}
    objective:
      coordination: uni_r
      rationale: shift the blade away from the other carrot
      terms:
        - {kind: keep_away, point: knife.edge, obstacle: carrot2, margin: 0.06, weight: 2.0}
        - {kind: reach, point: knife.edge, target: board.top, when: any, tolerance: 0.006}
    adapted: {x: -0.012}
  peeler_on_board:
    kind: environment
    description: a peeler lies on the board where the first cut goes down
    changes:
      obstacles:
        - {name: peeler, shape: box, size: [0.015, 0.01, 0.005], at: board.top, offset: [-0.04, -0.02, 0.0], on_top: true, rgba: [0.2, 0.3, 0.8, 1.0]}
    feedback:
      - there's a peeler there, cut further toward the tip
      - don't hit the peeler, move both cuts down the carrot
      - the blue peeler is in the way of your first cut
      - cut past the peeler
      - avoid the peeler on the board, cut nearer the tip
    coordination: uni_r
    intent:
      kind: all
      of:
        - {kind: clear_of, object: peeler, margin: 0.002}
        - {kind: cuts, count: 2}
    objective:
      coordination: uni_r
      rationale: both cuts below the peeler
      terms:
        - {kind: offset, point: knife.edge, direction: right, distance: 0.025, when: all, weight: 2.0}
        - {kind: keep_away, point: knife.edge, obstacle: peeler, margin: 0.05}
        - {kind: reach, point: knife.edge, target: board.top, when: any, tolerance: 0.006}
    adapted: {cuts: [-0.105, -0.13]}
  thin_slices:
    kind: preference
    description: the user wants thinner slices
    feedback:
      - cut thinner slices
      - make the slices thinner please
      - closer cuts, thinner pieces
      - I want thin slices
      - slice it thinner
    coordination: uni_r
    intent: {kind: cuts, count: 2, spacing: [0.01, 0.02]}
    objective:
      coordination: uni_r
      rationale: the second cut closer to the first
      terms:
        - {kind: offset, point: knife.edge, direction: left, distance: 0.013, weight: 2.0}
        - {kind: reach, point: knife.edge, target: board.top, when: any, tolerance: 0.006}
    adapted: {cuts: [-0.08, -0.097]}
  thick_slices:
    kind: preference
    description: the user wants thicker slices
    feedback:
      - cut thicker slices
      - make the pieces bigger
      - wider slices please
      - I want chunky slices
      - cut them further apart
    coordination: uni_r
    intent: {kind: cuts, count: 2, spacing: [0.045, 1.0]}
    objective:
      coordination: uni_r
      rationale: the second cut further from the first
      terms:
        - {kind: offset, point: knife.edge, direction: right, distance: 0.02, weight: 2.0}
        - {kind: reach, point: knife.edge, target: board.top, when: any, tolerance: 0.006}
    adapted: {cuts: [-0.08, -0.13]}
  near_tip:
    kind: preference
    description: the user wants the slices cut near the tip
    feedback:
      - cut near the tip
      - slice the end of the carrot
      - cut further from my hand, by the tip
      - take the slices from the tip
      - start cutting at the thin end
    coordination: uni_r
    intent: {kind: cuts, count: 2, within: [-0.08, -0.045]}
    objective:
      coordination: uni_r
      rationale: both cuts moved toward the tip
      terms:
        - {kind: offset, point: knife.edge, direction: right, distance: 0.028, when: all, weight: 2.0}
        - {kind: reach, point: knife.edge, target: carrot.tip, when: any}
    adapted: {cuts: [-0.11, -0.135]}
