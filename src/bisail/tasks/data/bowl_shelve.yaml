# BowlShelve variations (paper Sec. V-E): object, environment and human-preference changes.
# changes: keys BowlShelve.layout reads; intent: bisail.tasks.predicates; objective: bisail.reasoning
# Objective JSON; adapted: the plan of a hand-made motion meeting the intent (BowlShelve.keyframes).
variations:
  tall_bowl:
    kind: object
    description: a bowl twice as deep, held at the same rim height, so the nominal skill pushes it into the board
    changes: {bowl_half_height: 0.055}
    feedback:
      - this bowl is deeper, don't push it into the shelf
      - it's a taller bowl, set it down higher
      - careful, the bottom of this bowl hangs lower, stop before it hits the board
      - the bowl is deeper than the last one, place it gently on the shelf
      - lower it less, this bowl is taller
    coordination: sym
    intent:
      kind: all
      of:
        - {kind: height_above, point: bowl.bottom, keypoint: shelf.lower.center, low: -0.002, high: 0.02}
        - {kind: clear_of, object: shelf.lower, points: [bowl.bottom], margin: 0.0}
    objective:
      coordination: sym
      rationale: the bowl's bottom must end just above the lower board instead of below it
      terms:
        - {kind: reach, point: bowl.bottom, target: shelf.lower.center, when: end, tolerance: 0.015, weight: 2.0}
        - {kind: keep_away, point: bowl.bottom, obstacle: shelf.lower, margin: 0.004}
    adapted: {}
  short_bowl:
    kind: object
    description: a shallow bowl, held at the same rim height, so the nominal skill lets it drop from 2.5 cm
    changes: {bowl_half_height: 0.025}
    feedback:
      - this bowl is shallow, bring it all the way down to the shelf
      - don't drop it, lower it onto the board
      - it's a flat bowl, put it down lower
      - set it down gently, it's still hanging above the shelf
      - go lower before you let go, the bowl is shorter
    coordination: sym
    intent: {kind: height_above, point: bowl.bottom, keypoint: shelf.lower.center, low: -0.002, high: 0.015}
    objective:
      coordination: sym
      rationale: the shallow bowl's bottom must end on the lower board, not above it
      terms:
        - {kind: reach, point: bowl.bottom, target: shelf.lower.center, when: end, tolerance: 0.008, weight: 2.0}
        - {kind: keep_away, point: bowl.bottom, obstacle: shelf.lower, margin: 0.003}
    adapted: {}
  ladle_in_bowl:
    kind: object
    description: a ladle stands 15 cm above the rim and does not fit under the top board
    changes: {ladle: true}
    feedback:
      - the ladle won't fit on the lower shelf, put the bowl on the top shelf
      - there's a ladle sticking out, use the top shelf
      - careful with the ladle, it hits the shelf above, go to the top board instead
      - put it up top so the ladle has room
      - the ladle is too tall for the bottom shelf, place the bowl on the top one
    coordination: sym
    intent:
      kind: all
      of:
        - {kind: height_above, point: bowl.bottom, keypoint: shelf.top.center, low: -0.002, high: 0.02}
        - {kind: clear_of, object: shelf.top, points: [ladle.tip], margin: 0.01}
    objective:
      coordination: sym
      rationale: the ladle needs the free space above the top board
      terms:
        - {kind: reach, point: bowl.bottom, target: shelf.top.center, when: end, tolerance: 0.02, weight: 2.0}
        - {kind: keep_away, point: ladle.tip, obstacle: shelf.top, margin: 0.02}
    adapted: {goal: shelf.top.center}
  vase_in_path:
    kind: environment
    description: a vase stands on the table between the bowl and the shelf
    changes:
      obstacles:
        - {name: vase, shape: cylinder, size: [0.02, 0.07], at: path.mid, offset: [0.035, 0.0, 0.0], rgba: [0.2, 0.5, 0.8, 1.0]}
    feedback:
      - there's a vase in the way, lift the bowl over it
      - mind the vase, carry the bowl higher
      - go over the vase, don't knock it over
      - a vase is standing between you and the shelf, pass above it
      - don't hit the blue vase, raise the bowl while you carry it
    coordination: sym
    intent:
      kind: all
      of:
        - {kind: clear_of, object: vase, margin: 0.01}
        - {kind: ends_in, point: bowl.center, region: shelf.lower.space}
    objective:
      coordination: sym
      rationale: the bowl must pass above the vase and still end on the lower board
      terms:
        - {kind: pass_above, point: bowl.bottom, obstacle: vase, margin: 0.03, weight: 2.0}
        - {kind: keep_away, point: bowl.center, obstacle: vase, margin: 0.08}
        - {kind: reach, point: bowl.center, target: shelf.lower.space, when: end}
    adapted: {via_height: 0.17}
  lamp_above:
    kind: environment
    description: a lamp hangs low over the carrying path
    changes:
      obstacles:
        - {name: lamp, shape: box, size: [0.04, 0.04, 0.02], at: path.mid, z: 0.21, rgba: [0.95, 0.85, 0.3, 1.0]}
    feedback:
      - watch out for the lamp, keep the bowl low
      - don't lift it so high, there's a lamp above
      - carry it lower, you'll hit the lamp
      - stay under the lamp while you carry the bowl
      - the lamp is hanging in the way, move the bowl close to the table
    coordination: sym
    intent:
      kind: all
      of:
        - {kind: clear_of, object: lamp, margin: 0.01}
        - {kind: ends_in, point: bowl.center, region: shelf.lower.space}
    objective:
      coordination: sym
      rationale: the bowl's rim must stay below the lamp
      terms:
        - {kind: keep_away, point: bowl.rim, obstacle: lamp, margin: 0.03, weight: 2.0}
        - {kind: keep_away, point: left, obstacle: lamp, margin: 0.03}
        - {kind: keep_away, point: right, obstacle: lamp, margin: 0.03}
        - {kind: reach, point: bowl.center, target: shelf.lower.space, when: end}
    adapted: {lift: -0.005}
  cup_on_shelf:
    kind: environment
    description: a cup already stands at the back of the lower board
    changes:
      obstacles:
        - {name: cup, shape: cylinder, size: [0.025, 0.045], at: shelf.lower.center, offset: [0.055, 0.0, 0.0], on_top: true, rgba: [0.9, 0.3, 0.3, 1.0]}
    feedback:
      - there's a cup at the back of the shelf, leave the bowl at the front
      - don't push the bowl into the red cup, stop closer to the edge
      - the back of the shelf is taken by a cup, put the bowl in front of it
      - place the bowl near the front edge, the cup is behind
      - not so deep, you'll hit the cup
    coordination: sym
    intent:
      kind: all
      of:
        - {kind: clear_of, object: cup, margin: 0.003}
        - {kind: ends_in, point: bowl.center, region: shelf.lower.space}
    objective:
      coordination: sym
      rationale: the bowl stays on the lower board but in front of the cup
      terms:
        - {kind: keep_away, point: bowl.center, obstacle: cup, margin: 0.075, weight: 2.0}
        - {kind: offset, point: bowl.center, direction: backward, distance: 0.04}
        - {kind: reach, point: bowl.center, target: shelf.lower.space, when: end}
    adapted: {offset: [-0.04, 0.0, 0.0]}
  top_shelf:
    kind: preference
    description: the user wants the bowl on the top shelf
    feedback:
      - put it on the top shelf
      - the bowl goes on the upper shelf please
      - I'd like it up top
      - place the bowl on the higher board
      - not the bottom shelf, the top one
    coordination: sym
    intent:
      kind: all
      of:
        - {kind: height_above, point: bowl.bottom, keypoint: shelf.top.center, low: -0.002, high: 0.02}
        - {kind: ends_in, point: bowl.center, region: shelf.top.space}
    objective:
      coordination: sym
      rationale: the target board changes from the lower to the top one
      terms:
        - {kind: reach, point: bowl.bottom, target: shelf.top.center, when: end, tolerance: 0.02, weight: 2.0}
        - {kind: reach, point: bowl.center, target: shelf.top.space, when: end}
    adapted: {goal: shelf.top.center}
  left_side:
    kind: preference
    description: the user wants the bowl on the left side of the lower shelf
    feedback:
      - put it on the left side of the shelf
      - more to the left please
      - place the bowl on the left part of the lower shelf
      - shift it left, I keep the bowls on the left
      - set it down further left
    coordination: sym
    intent: {kind: ends_in, point: bowl.center, region: shelf.lower.left}
    objective:
      coordination: sym
      rationale: the same board, its left part
      terms:
        - {kind: reach, point: bowl.center, target: shelf.lower.left, when: end, weight: 2.0}
        - {kind: offset, point: bowl.center, direction: left, distance: 0.1}
    adapted: {offset: [0.0, 0.1, 0.0]}
  right_side:
    kind: preference
    description: the user wants the bowl on the right side of the lower shelf
    feedback:
      - put it on the right side of the shelf
      - a bit more to the right please
      - place the bowl on the right part of the lower shelf
      - shift it right, the left side is for plates
      - set it down further right
    coordination: sym
    intent: {kind: ends_in, point: bowl.center, region: shelf.lower.right}
    objective:
      coordination: sym
      rationale: the same board, its right part
      terms:
        - {kind: reach, point: bowl.center, target: shelf.lower.right, when: end, weight: 2.0}
        - {kind: offset, point: bowl.center, direction: right, distance: 0.1}
    adapted: {offset: [0.0, -0.1, 0.0]}
  carry_higher:
    kind: preference
    description: the user wants the bowl lifted higher while it is carried
    feedback:
      - lift it higher while you carry it
      - raise the bowl more on the way
      - carry the bowl higher above the table
      - lift the bowl up more before moving to the shelf
      - higher please, then put it on the shelf
    coordination: sym
    intent:
      kind: all
      of:
        - {kind: min_height, point: bowl.center, above: bowl.start, height: 0.1}
        - {kind: ends_in, point: bowl.center, region: shelf.lower.space}
    objective:
      coordination: sym
      rationale: a higher carrying arc, the same goal
      terms:
        - {kind: pass_above, point: bowl.center, height: 0.27, weight: 2.0}
        - {kind: reach, point: bowl.center, target: shelf.lower.space, when: end}
    adapted: {lift: 0.12}
