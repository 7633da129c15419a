# SteakFlip variations (paper Sec. V-E). The flipping (right) arm's motion changes; the left keeps
# holding the pan: uni_r. Intents on the steak use its simulated flight (steak.center / steak.top).
variations:
  small_pan:
    kind: object
    description: a small pan; flipped as usual the steak lands off centre, half over the rim
    changes: {pan_radius: 0.07}
    feedback:
      - it's a small pan, flip it into the middle
      - flip it a bit further back, it's landing on the edge
      - this pan is tiny, aim for the centre
      - don't flip it so far, keep it in the middle of the pan
      - the steak goes over the rim, flip it closer
    coordination: uni_r
    intent:
      kind: all
      of:
        - {kind: flipped, object: steak}
        - {kind: ends_near, point: steak.center, keypoint: pan.center, tol: 0.019}
    objective:
      coordination: uni_r
      rationale: the steak lands about 6 cm past the blade; flip from 3 cm further back
      terms:
        - {kind: offset, point: right, direction: backward, distance: 0.03, when: all, weight: 2.0}
    adapted: {dx: -0.03}
  big_steak:
    kind: object
    description: a steak 10 cm long; it tips further and lands near the far rim
    changes: {steak_half_length: 0.05}
    feedback:
      - it's a big steak, flip it further back so it lands in the middle
      - this one is longer, it's landing near the edge
      - aim the flip closer to you, the steak is big
      - flip it toward the centre, it's a large piece
      - bring the spatula back a bit before flipping, the steak is long
    coordination: uni_r
    intent:
      kind: all
      of:
        - {kind: flipped, object: steak}
        - {kind: ends_near, point: steak.center, keypoint: pan.center, tol: 0.02}
    objective:
      coordination: uni_r
      rationale: a longer steak lands further from the blade; flip from further back
      terms:
        - {kind: offset, point: right, direction: backward, distance: 0.04, when: all, weight: 2.0}
    adapted: {dx: -0.04}
  thick_steak:
    kind: object
    description: a steak twice as thick, which needs more height to turn over
    changes: {steak_half_height: 0.016}
    feedback:
      - it's a thick steak, lift it higher before you flip
      - this one is thicker, give it more room to turn
      - raise the spatula more, the steak is thick
      - lift it up higher first, it's a thick cut
      - go higher before flipping, it needs space
    coordination: uni_r
    intent:
      kind: all
      of:
        - {kind: flipped, object: steak}
        - {kind: min_height, point: spatula.center, height: 0.17, above: pan.center}
    objective:
      coordination: uni_r
      rationale: lift the blade about 18 cm above the pan
      terms:
        - {kind: reach, point: spatula.center, target: pan.above, when: any, tolerance: 0.03, weight: 2.0}
    adapted: {lift: 0.1}
  hood_above:
    kind: environment
    description: a range hood hangs 14 cm above the pan, where the spatula goes after the flip
    changes:
      obstacles:
        - {name: hood, shape: box, size: [0.14, 0.14, 0.01], at: pan.center, offset: [0.0, 0.0, 0.14], on_top: true, rgba: [0.7, 0.7, 0.75, 1.0]}
    feedback:
      - mind the hood above, stay lower
      - don't lift so high, you'll hit the hood
      - there's a hood over the pan, flip it lower
      - keep the spatula under the hood
      - careful, the extractor is right above, stay low
    coordination: uni_r
    intent:
      kind: all
      of:
        - {kind: flipped, object: steak}
        - {kind: clear_of, object: hood, points: [right, spatula.center, spatula.tip], margin: 0.01}
    objective:
      coordination: uni_r
      rationale: stay well below the hood
      terms:
        - {kind: keep_away, point: spatula.center, obstacle: hood, margin: 0.06, weight: 2.0}
        - {kind: keep_away, point: right, obstacle: hood, margin: 0.06}
    adapted: {lift: 0.03, away: 0.0}
  shaker_in_pan:
    kind: environment
    description: a salt shaker stands in the pan where the steak would land
    changes:
      obstacles:
        - {name: shaker, shape: cylinder, size: [0.015, 0.03], at: pan.center, offset: [0.065, 0.0, 0.001], on_top: true, rgba: [0.95, 0.95, 0.95, 1.0]}
    feedback:
      - there's a shaker in the pan, don't flip the steak onto it
      - mind the salt shaker, land it further from it
      - flip it away from the shaker
      - the shaker is in the way, flip it closer to you
      - careful, don't knock the salt over with the steak
    coordination: uni_r
    intent:
      kind: all
      of:
        - {kind: flipped, object: steak}
        - {kind: clear_of, object: shaker, points: [steak.center], margin: 0.04}
    objective:
      coordination: uni_r
      rationale: flip from further back so the steak lands clear of the shaker
      terms:
        - {kind: offset, point: right, direction: backward, distance: 0.04, when: all, weight: 2.0}
        - {kind: keep_away, point: spatula.edge, obstacle: shaker, margin: 0.06}
    adapted: {dx: -0.04}
  sauce_spot:
    kind: environment
    description: a puddle of sauce where the steak would land
    changes:
      obstacles:
        - {name: sauce, shape: cylinder, size: [0.035, 0.002], at: pan.center, offset: [0.03, 0.0, 0.001], on_top: true, rgba: [0.6, 0.1, 0.05, 1.0]}
    feedback:
      - don't flip it into the sauce, put it on the left
      - there's sauce in the middle, land it on the left side
      - flip it to the left of the sauce
      - keep the steak out of the sauce, go left
      - the sauce is right there, flip it further left
    coordination: uni_r
    intent:
      kind: all
      of:
        - {kind: flipped, object: steak}
        - {kind: clear_of, object: sauce, points: [steak.center], margin: 0.02}
    objective:
      coordination: uni_r
      rationale: flip over the left part of the pan, clear of the sauce
      terms:
        - {kind: offset, point: right, direction: left, distance: 0.07, when: all, weight: 2.0}
        - {kind: keep_away, point: spatula.center, obstacle: sauce, margin: 0.07}
    adapted: {dy: 0.07}
  near_side:
    kind: preference
    description: the user wants the steak on the near half of the pan
    feedback:
      - flip it onto the near side
      - land it closer to me
      - put it on the front half of the pan
      - flip it toward me, not the far side
      - the near side is hotter, flip it there
    coordination: uni_r
    intent:
      kind: all
      of:
        - {kind: flipped, object: steak}
        - {kind: ends_in, point: steak.center, region: pan.near}
    objective:
      coordination: uni_r
      rationale: flip from 6 cm further back
      terms:
        - {kind: offset, point: right, direction: backward, distance: 0.06, when: all, weight: 2.0}
    adapted: {dx: -0.06}
  left_side:
    kind: preference
    description: the user wants the steak on the left half of the pan
    feedback:
      - flip it onto the left side of the pan
      - land it on the left
      - put it on the left half
      - flip it a bit to the left
      - the left side is free, flip it there
    coordination: uni_r
    intent:
      kind: all
      of:
        - {kind: flipped, object: steak}
        - {kind: ends_in, point: steak.center, region: pan.left}
    objective:
      coordination: uni_r
      rationale: flip over the left half
      terms:
        - {kind: offset, point: right, direction: left, distance: 0.045, when: all, weight: 2.0}
    adapted: {dy: 0.045}
  right_side:
    kind: preference
    description: the user wants the steak on the right half of the pan
    feedback:
      - flip it onto the right side of the pan
      - land it on the right
      - put it on the right half
      - flip it a bit to the right
      - the right side is free, flip it there
    coordination: uni_r
    intent:
      kind: all
      of:
        - {kind: flipped, object: steak}
        - {kind: ends_in, point: steak.center, region: pan.right}
    objective:
      coordination: uni_r
      rationale: flip over the right half
      terms:
        - {kind: offset, point: right, direction: right, distance: 0.045, when: all, weight: 2.0}
    adapted: {dy: -0.045}
  keep_low:
    kind: preference
    description: the user wants the spatula kept low over the pan (oil spatters)
    feedback:
      - keep it low, don't lift the spatula so high
      - flip it lower, it splashes oil everywhere
      - stay closer to the pan
      - less height, just a small flip
      - don't raise it that much
    coordination: uni_r
    intent:
      kind: all
      of:
        - {kind: flipped, object: steak}
        - {kind: max_height, point: spatula.center, height: 0.09, above: pan.center}
    objective:
      coordination: uni_r
      rationale: the blade stays within 9 cm of the pan
      terms:
        - {kind: stay_in_region, point: spatula.center, region: pan.low, when: all, weight: 2.0}
    adapted: {lift: 0.02, away: 0.0}
