# PotPlace variations (paper Sec. V-E). changes: keys PotPlace.layout reads; intent:
# bisail.tasks.predicates; objective: Objective JSON; adapted: a CarryTask plan meeting the intent.
variations:
  tall_pot:
    kind: object
    description: a stock pot 5 cm deeper, held by the same handles, so the nominal skill drives it into the burner
    changes: {pot_half_height: 0.075}
    feedback:
      - this pot is taller, don't slam it into the burner
      - it's a deep pot, stop higher above the stove
      - careful, the bottom of this pot hangs lower
      - set the big pot down gently, it's deeper than the other one
      - lower it less, it's a stock pot
    coordination: sym
    intent:
      kind: all
      of:
        - {kind: height_above, point: pot.bottom, keypoint: burner.left, low: -0.002, high: 0.02}
        - {kind: clear_of, object: burner.left, points: [pot.bottom], margin: 0.0}
    objective:
      coordination: sym
      rationale: the deeper pot's bottom must end just above the burner
      terms:
        - {kind: reach, point: pot.bottom, target: burner.left, when: end, tolerance: 0.015, weight: 2.0}
        - {kind: keep_away, point: pot.bottom, obstacle: burner.left, margin: 0.004}
    adapted: {lift: 0.14}
  short_pot:
    kind: object
    description: a shallow saucepan held by the same handles, so the nominal skill drops it from 3 cm
    changes: {pot_half_height: 0.035}
    feedback:
      - this one is shallow, bring it all the way down to the burner
      - don't drop the saucepan, lower it onto the burner
      - go lower before letting go
      - put it down properly, it's still hovering
      - it's a flat pan, set it down lower
    coordination: sym
    intent: {kind: height_above, point: pot.bottom, keypoint: burner.left, low: -0.002, high: 0.015}
    objective:
      coordination: sym
      rationale: the shallow pot's bottom must end on the burner
      terms:
        - {kind: reach, point: pot.bottom, target: burner.left, when: end, tolerance: 0.008, weight: 2.0}
        - {kind: keep_away, point: pot.bottom, obstacle: burner.left, margin: 0.003}
    adapted: {}
  full_pot:
    kind: object
    description: the pot is full of soup and must not be lifted more than needed
    feedback:
      - it's full of soup, don't lift it so high
      - keep the pot low, it will spill
      - the pot is full, just slide it over at the same height
      - careful, it's heavy and full, no big lift
      - move it low and steady, it's full to the brim
    coordination: sym
    intent:
      kind: all
      of:
        - {kind: max_height, point: pot.center, height: 0.195}
        - {kind: ends_in, point: pot.center, region: burner.left.space}
    objective:
      coordination: sym
      rationale: a flat carrying path, the same burner
      terms:
        - {kind: stay_in_region, point: pot.center, region: low_band, weight: 2.0}
        - {kind: reach, point: pot.center, target: burner.left.space, when: end}
    adapted: {lift: 0.0}
  kettle_in_path:
    kind: environment
    description: a tall kettle stands between the pot and the stove
    changes:
      obstacles:
        - {name: kettle, shape: cylinder, size: [0.02, 0.1], at: path.mid, rgba: [0.3, 0.6, 0.4, 1.0]}
    feedback:
      - the kettle is in the way, lift the pot over it
      - go over the green kettle
      - don't knock the kettle over, carry the pot higher
      - pass above the kettle on your way to the stove
      - mind the kettle, raise the pot
    coordination: sym
    intent:
      kind: all
      of:
        - {kind: clear_of, object: kettle, margin: 0.01}
        - {kind: ends_in, point: pot.center, region: burner.left.space}
    objective:
      coordination: sym
      rationale: pass above the kettle, same burner
      terms:
        - {kind: pass_above, point: pot.bottom, obstacle: kettle, margin: 0.03, weight: 2.0}
        - {kind: reach, point: pot.center, target: burner.left.space, when: end}
    adapted: {via_height: 0.23}
  pan_on_burner:
    kind: environment
    description: a pan already sits on the left burner
    changes:
      obstacles:
        - {name: pan, shape: cylinder, size: [0.07, 0.02], at: burner.left, on_top: true, rgba: [0.25, 0.25, 0.3, 1.0]}
    feedback:
      - there's a pan on that burner, use the right one
      - the left burner is taken, put the pot on the other burner
      - move it to the right burner, the pan is in the way
      - not there, there's already a pan, use the free burner
      - put the pot on the empty burner on the right
    coordination: sym
    intent:
      kind: all
      of:
        - {kind: clear_of, object: pan, margin: 0.005}
        - {kind: ends_in, point: pot.center, region: burner.right.space}
    objective:
      coordination: sym
      rationale: the free burner is the right one
      terms:
        - {kind: reach, point: pot.center, target: burner.right.space, when: end, weight: 2.0}
        - {kind: keep_away, point: pot.bottom, obstacle: pan, margin: 0.03}
    adapted: {goal: burner.right}
  range_hood:
    kind: environment
    description: a low range hood hangs over the front of the stove
    changes:
      obstacles:
        - {name: hood, shape: box, size: [0.14, 0.06, 0.02], at: stove.top.center, offset: [-0.08, 0.12, 0.0], z: 0.28, rgba: [0.6, 0.6, 0.65, 1.0]}
    feedback:
      - watch the hood, keep the pot lower
      - don't lift it into the extractor hood
      - stay under the hood while you carry it
      - the hood hangs low, carry the pot close to the stove
      - lower, you'll hit the hood
    coordination: sym
    intent:
      kind: all
      of:
        - {kind: clear_of, object: hood, margin: 0.01}
        - {kind: ends_in, point: pot.center, region: burner.left.space}
    objective:
      coordination: sym
      rationale: the pot's rim must stay under the hood
      terms:
        - {kind: keep_away, point: pot.rim, obstacle: hood, margin: 0.03, weight: 2.0}
        - {kind: reach, point: pot.center, target: burner.left.space, when: end}
    adapted: {lift: 0.0}
  right_burner:
    kind: preference
    description: the user wants the right burner
    feedback:
      - use the right burner
      - put it on the other burner please
      - the right one, not the left
      - I want the pot on the right burner
      - place it on the burner on the right side
    coordination: sym
    intent: {kind: ends_in, point: pot.center, region: burner.right.space}
    objective:
      coordination: sym
      rationale: another burner, the same kind of placement
      terms:
        - {kind: reach, point: pot.center, target: burner.right.space, when: end, weight: 2.0}
        - {kind: reach, point: pot.bottom, target: burner.right, when: end, tolerance: 0.02}
    adapted: {goal: burner.right}
  back_of_burner:
    kind: preference
    description: the user wants the pot further back on the burner
    feedback:
      - push it further back on the burner
      - a bit further back please
      - place the pot towards the back of the burner
      - not at the front edge, move it back
      - set it down further from me
    coordination: sym
    intent: {kind: ends_in, point: pot.center, region: burner.left.back}
    objective:
      coordination: sym
      rationale: the same burner, 4 cm further back
      terms:
        - {kind: offset, point: pot.center, direction: forward, distance: 0.04, weight: 2.0}
        - {kind: reach, point: pot.center, target: burner.left.back, when: end}
    adapted: {offset: [0.04, 0.0, 0.0]}
  carry_higher:
    kind: preference
    description: the user wants the pot lifted higher while it is carried
    feedback:
      - lift it higher on the way
      - carry the pot higher above the table
      - raise the pot more before moving it
      - higher please, then onto the burner
      - lift it up more while you carry it
    coordination: sym
    intent:
      kind: all
      of:
        - {kind: min_height, point: pot.center, above: pot.start, height: 0.15}
        - {kind: ends_in, point: pot.center, region: burner.left.space}
    objective:
      coordination: sym
      rationale: a higher carrying arc, the same goal
      terms:
        - {kind: pass_above, point: pot.center, height: 0.3, weight: 2.0}
        - {kind: reach, point: pot.center, target: burner.left.space, when: end}
    adapted: {lift: 0.2}
