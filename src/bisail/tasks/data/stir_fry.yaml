# StirFry variations (paper Sec. V-E). The stirring (right) arm's motion changes; the left keeps
# holding the pan: uni_r.
variations:
  big_pan:
    kind: object
    description: a wide pan; the nominal circles leave its outer part unstirred
    changes: {pan_radius: 0.15}
    feedback:
      - it's a big pan, stir all of it
      - make wider circles, the edges aren't stirred
      - stir further out, this pan is larger
      - cover the whole pan, not just the middle
      - bigger circles please, it's a wide pan
    coordination: uni_r
    intent: {kind: covers, point: spatula.tip, region: pan.surface, share: 0.55, radius: 0.03, height: 0.015}
    objective:
      coordination: uni_r
      rationale: wider circles over the larger pan
      terms:
        - {kind: coverage, point: spatula.tip, region: pan.surface, radius: 0.03, height: 0.015, weight: 3.0}
    adapted: {radius: 0.07}
  small_pan:
    kind: object
    description: a small pan; the nominal circles run over its rim
    changes: {pan_radius: 0.06}
    feedback:
      - it's a small pan, stay inside it
      - smaller circles, you're going over the edge
      - keep the spatula in the pan
      - this pan is tiny, stir just the middle
      - don't scrape past the rim, tighter circles
    coordination: uni_r
    intent:
      kind: all
      of:
        - {kind: stays_over, point: spatula.tip, region: pan.surface, height: 0.015, tol: 0.0}
        - {kind: covers, point: spatula.tip, region: pan.surface, share: 0.6, radius: 0.03, height: 0.015}
    objective:
      coordination: uni_r
      rationale: tighter circles inside the small pan
      terms:
        - {kind: stay_in_region, point: spatula.tip, region: pan.surface, when: all, weight: 3.0}
        - {kind: coverage, point: spatula.tip, region: pan.surface, radius: 0.03, height: 0.015}
    adapted: {radius: 0.025}
  more_food:
    kind: object
    description: the pan is fuller; the nominal spatula digs 2.5 cm into the food and its stick hits the pan
    changes: {food_rise: 0.025}
    feedback:
      - there's more food now, stir higher
      - don't dig so deep, the pan is fuller
      - lift the spatula a bit, stir on top of the food
      - stay on the surface, it's full
      - stir higher up, you're pushing into the food
    coordination: uni_r
    intent:
      kind: all
      of:
        - {kind: clear_of, object: pan, points: [spatula.tip], margin: 0.0}
        - {kind: covers, point: spatula.tip, region: pan.surface, share: 0.4, radius: 0.03, height: 0.015}
    objective:
      coordination: uni_r
      rationale: the blade rides on the higher food surface
      terms:
        - {kind: offset, point: spatula.tip, direction: up, distance: 0.025, when: all, weight: 2.0}
        - {kind: coverage, point: spatula.tip, region: pan.surface, radius: 0.03, height: 0.015}
    adapted: {}
  lid_far:
    kind: environment
    description: a lid leans over the far rim of the pan
    changes:
      obstacles:
        - {name: lid, shape: box, size: [0.03, 0.1, 0.01], at: pan.center, offset: [0.13, 0.0, 0.16], on_top: true, rgba: [0.7, 0.7, 0.75, 1.0]}
    feedback:
      - mind the lid, stir the near side
      - the lid is over the back, stay at the front of the pan
      - don't hit the lid, stir closer to me
      - keep away from the lid and stir the front part
      - stir the near half, the lid is in the way
    coordination: uni_r
    intent:
      kind: all
      of:
        - {kind: clear_of, object: lid, margin: 0.003}
        - {kind: covers, point: spatula.tip, region: pan.surface.near, share: 0.6, radius: 0.03, height: 0.015}
    objective:
      coordination: uni_r
      rationale: stir the half away from the lid
      terms:
        - {kind: stay_in_region, point: spatula.tip, region: pan.surface.near, when: all, weight: 8.0}
        - {kind: keep_away, point: spatula.tip, obstacle: lid, margin: 0.05}
        - {kind: coverage, point: spatula.tip, region: pan.surface.near, radius: 0.03, height: 0.015, weight: 0.5}
    adapted: {side: near, radius: 0.04}
  egg_left:
    kind: environment
    description: a fried egg sits on the left of the pan
    changes:
      obstacles:
        - {name: egg, shape: cylinder, size: [0.025, 0.008], at: pan.center, offset: [0.0, 0.05, 0.001], on_top: true, rgba: [0.98, 0.95, 0.8, 1.0]}
    feedback:
      - don't break the egg, stir the right side
      - leave the egg alone, stir on the right
      - the egg is on the left, only stir the other side
      - stir around the egg, on the right half
      - careful with the egg, keep to the right
    coordination: uni_r
    intent:
      kind: all
      of:
        - {kind: clear_of, object: egg, margin: 0.003}
        - {kind: covers, point: spatula.tip, region: pan.surface.right, share: 0.6, radius: 0.03, height: 0.015}
    objective:
      coordination: uni_r
      rationale: stir the half without the egg
      terms:
        - {kind: stay_in_region, point: spatula.tip, region: pan.surface.right, when: all, weight: 8.0}
        - {kind: keep_away, point: spatula.tip, obstacle: egg, margin: 0.05}
        - {kind: coverage, point: spatula.tip, region: pan.surface.right, radius: 0.03, height: 0.015, weight: 0.5}
    adapted: {side: right, radius: 0.04}
  tongs_right:
    kind: environment
    description: tongs lie across the right of the pan
    changes:
      obstacles:
        - {name: tongs, shape: box, size: [0.05, 0.008, 0.006], at: pan.center, offset: [0.0, -0.055, 0.001], on_top: true, rgba: [0.5, 0.5, 0.55, 1.0]}
    feedback:
      - the tongs are on the right, stir the left side
      - don't hit the tongs, stay on the left
      - stir the left half, the tongs are in the way
      - avoid the tongs, stir on the left
      - leave the tongs, stir the other side
    coordination: uni_r
    intent:
      kind: all
      of:
        - {kind: clear_of, object: tongs, margin: 0.003}
        - {kind: covers, point: spatula.tip, region: pan.surface.left, share: 0.6, radius: 0.03, height: 0.015}
    objective:
      coordination: uni_r
      rationale: stir the half without the tongs
      terms:
        - {kind: stay_in_region, point: spatula.tip, region: pan.surface.left, when: all, weight: 8.0}
        - {kind: keep_away, point: spatula.tip, obstacle: tongs, margin: 0.05}
        - {kind: coverage, point: spatula.tip, region: pan.surface.left, radius: 0.03, height: 0.015, weight: 0.5}
    adapted: {side: left, radius: 0.04}
  left_side:
    kind: preference
    description: the user wants only the left side of the pan stirred
    feedback:
      - stir the left side
      - only the left part of the pan
      - just stir on the left
      - keep to the left side of the pan
      - stir the left half
    coordination: uni_r
    intent:
      kind: all
      of:
        - {kind: stays_over, point: spatula.tip, region: pan.surface.left, height: 0.015, tol: 0.02}
        - {kind: covers, point: spatula.tip, region: pan.surface.left, share: 0.6, radius: 0.03, height: 0.015}
    objective:
      coordination: uni_r
      rationale: the same stirring, restricted to the left side
      terms:
        - {kind: stay_in_region, point: spatula.tip, region: pan.surface.left, when: all, weight: 8.0}
        - {kind: coverage, point: spatula.tip, region: pan.surface.left, radius: 0.03, height: 0.015, weight: 0.5}
    adapted: {side: left, radius: 0.04}
  right_side:
    kind: preference
    description: the user wants only the right side of the pan stirred
    feedback:
      - stir the right side
      - only the right part of the pan
      - just stir on the right
      - keep to the right side of the pan
      - stir the right half
    coordination: uni_r
    intent:
      kind: all
      of:
        - {kind: stays_over, point: spatula.tip, region: pan.surface.right, height: 0.015, tol: 0.02}
        - {kind: covers, point: spatula.tip, region: pan.surface.right, share: 0.6, radius: 0.03, height: 0.015}
    objective:
      coordination: uni_r
      rationale: the same stirring, restricted to the right side
      terms:
        - {kind: stay_in_region, point: spatula.tip, region: pan.surface.right, when: all, weight: 8.0}
        - {kind: coverage, point: spatula.tip, region: pan.surface.right, radius: 0.03, height: 0.015, weight: 0.5}
    adapted: {side: right, radius: 0.04}
  near_side:
    kind: preference
    description: the user wants only the near side of the pan stirred
    feedback:
      - stir the near side
      - only the front part of the pan
      - stir the half closest to me
      - keep to the front of the pan
      - stir the near half
    coordination: uni_r
    intent:
      kind: all
      of:
        - {kind: stays_over, point: spatula.tip, region: pan.surface.near, height: 0.015, tol: 0.02}
        - {kind: covers, point: spatula.tip, region: pan.surface.near, share: 0.6, radius: 0.03, height: 0.015}
    objective:
      coordination: uni_r
      rationale: the same stirring, restricted to the near side
      terms:
        - {kind: stay_in_region, point: spatula.tip, region: pan.surface.near, when: all, weight: 8.0}
        - {kind: coverage, point: spatula.tip, region: pan.surface.near, radius: 0.03, height: 0.015, weight: 0.5}
    adapted: {side: near, radius: 0.04}
