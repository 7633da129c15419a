# PlateWiping variations (paper Sec. V-E). Only the wiping (right) arm's motion changes in each:
# the adaptation is uni_r; the left keeps holding the plate where it is.
variations:
  big_plate:
    kind: object
    description: a serving plate 50% wider; the nominal strokes leave its outer ring dirty
    changes: {plate_half: [0.15, 0.15]}
    feedback:
      - this plate is bigger, wipe all of it
      - you're missing the edges, make wider strokes
      - cover the whole plate, it's a large one
      - wipe further out, the outside is still dirty
      - bigger plate, bigger strokes please
    coordination: uni_r
    intent: {kind: covers, point: sponge.bottom, region: plate.surface, share: 0.8, radius: 0.03, height: 0.015}
    objective:
      coordination: uni_r
      rationale: the sponge must sweep the larger plate's whole inner area
      terms:
        - {kind: coverage, point: sponge.bottom, region: plate.surface, radius: 0.03, height: 0.015, weight: 3.0}
    adapted: {scale: [1.5, 1.5]}
  small_plate:
    kind: object
    description: a saucer; the nominal strokes run off its edge
    changes: {plate_half: [0.065, 0.065]}
    feedback:
      - it's a small plate, stay on it
      - don't wipe past the edge of the saucer
      - smaller strokes, you're going off the plate
      - keep the sponge on the plate
      - this one is tiny, wipe just the plate
    coordination: uni_r
    intent:
      kind: all
      of:
        - {kind: stays_over, point: sponge.bottom, region: plate.surface, height: 0.015, tol: 0.01}
        - {kind: covers, point: sponge.bottom, region: plate.surface, share: 0.8, radius: 0.03, height: 0.015}
    objective:
      coordination: uni_r
      rationale: sweep the saucer without leaving it
      terms:
        - {kind: stay_in_region, point: sponge.bottom, region: plate.surface, when: all, weight: 3.0}
        - {kind: coverage, point: sponge.bottom, region: plate.surface, radius: 0.03, height: 0.015}
    adapted: {scale: [0.6, 0.5]}
  long_platter:
    kind: object
    description: a long rectangular platter; the nominal strokes miss its ends
    changes: {plate_half: [0.2, 0.08], plate_shape: box}
    feedback:
      - it's a long platter, wipe it end to end
      - go all the way to both ends
      - longer strokes, the ends are still dirty
      - this dish is longer, cover its full length
      - wipe the whole length of the tray
    coordination: uni_r
    intent: {kind: covers, point: sponge.bottom, region: plate.surface, share: 0.8, radius: 0.03, height: 0.015}
    objective:
      coordination: uni_r
      rationale: longer strokes along the platter
      terms:
        - {kind: coverage, point: sponge.bottom, region: plate.surface, radius: 0.03, height: 0.015, weight: 3.0}
    adapted: {scale: [2.0, 0.8]}
  faucet_above:
    kind: environment
    description: a faucet hangs over the far edge of the plate
    changes:
      obstacles:
        - {name: faucet, shape: box, size: [0.03, 0.1, 0.01], at: plate.center, offset: [0.12, 0.0, 0.15], on_top: true, rgba: [0.75, 0.75, 0.8, 1.0]}
    feedback:
      - mind the faucet, only wipe the near half
      - the tap is over the back of the plate, stay on the front half
      - don't hit the faucet, wipe the side closest to me
      - keep clear of the tap and clean the front part
      - avoid the faucet, work on the near half of the plate
    coordination: uni_r
    intent:
      kind: all
      of:
        - {kind: clear_of, object: faucet, margin: 0.005}
        - {kind: covers, point: sponge.bottom, region: plate.surface.near, share: 0.8, radius: 0.03, height: 0.015}
    objective:
      coordination: uni_r
      rationale: wipe the half away from the faucet
      terms:
        - {kind: keep_away, point: right, obstacle: faucet, margin: 0.17, weight: 2.0}
        - {kind: stay_in_region, point: sponge.bottom, region: plate.surface.near, when: all, weight: 2.0}
        - {kind: coverage, point: sponge.bottom, region: plate.surface.near, radius: 0.03, height: 0.015}
    adapted: {half: near}
  cup_on_plate:
    kind: environment
    description: a cup stands on the left half of the plate
    changes:
      obstacles:
        - {name: cup, shape: cylinder, size: [0.02, 0.03], at: plate.center, offset: [0.0, 0.045, 0.001], on_top: true, rgba: [0.9, 0.3, 0.3, 1.0]}
    feedback:
      - there's a cup on the plate, wipe the right half around it
      - don't knock the cup, clean the right side
      - avoid the red cup, only the right half
      - wipe the right part, the cup is on the left
      - leave the cup alone, wipe the other half of the plate
    coordination: uni_r
    intent:
      kind: all
      of:
        - {kind: clear_of, object: cup, margin: 0.003}
        - {kind: covers, point: sponge.bottom, region: plate.surface.right, share: 0.8, radius: 0.03, height: 0.015}
    objective:
      coordination: uni_r
      rationale: the cup blocks the left half
      terms:
        - {kind: keep_away, point: sponge.bottom, obstacle: cup, margin: 0.05, weight: 2.0}
        - {kind: coverage, point: sponge.bottom, region: plate.surface.right, radius: 0.03, height: 0.015, weight: 2.0}
    adapted: {half: right}
  knife_on_plate:
    kind: environment
    description: a knife lies across the right half of the plate
    changes:
      obstacles:
        - {name: knife, shape: box, size: [0.06, 0.008, 0.004], at: plate.center, offset: [0.0, -0.055, 0.001], on_top: true, rgba: [0.4, 0.4, 0.45, 1.0]}
    feedback:
      - a knife is lying on the right, wipe only the left half
      - careful with the knife, clean the other side
      - don't touch the knife, stay on the left half
      - the knife is on the plate, wipe the left part
      - avoid the knife on the right side of the plate
    coordination: uni_r
    intent:
      kind: all
      of:
        - {kind: clear_of, object: knife, margin: 0.003}
        - {kind: covers, point: sponge.bottom, region: plate.surface.left, share: 0.8, radius: 0.03, height: 0.015}
    objective:
      coordination: uni_r
      rationale: the knife blocks the right half
      terms:
        - {kind: keep_away, point: sponge.bottom, obstacle: knife, margin: 0.05, weight: 2.0}
        - {kind: coverage, point: sponge.bottom, region: plate.surface.left, radius: 0.03, height: 0.015, weight: 2.0}
    adapted: {half: left}
  left_half:
    kind: preference
    description: the user wants only the left half wiped
    feedback:
      - wipe the left half
      - only clean the left side of the plate
      - just the left half please
      - do the left part only
      - stay on the left half of the plate
    coordination: uni_r
    intent:
      kind: all
      of:
        - {kind: stays_over, point: sponge.bottom, region: plate.surface.left, height: 0.015, tol: 0.03}
        - {kind: covers, point: sponge.bottom, region: plate.surface.left, share: 0.8, radius: 0.03, height: 0.015}
    objective:
      coordination: uni_r
      rationale: the same wiping, restricted to the left half
      terms:
        - {kind: stay_in_region, point: sponge.bottom, region: plate.surface.left, when: all, weight: 2.0}
        - {kind: coverage, point: sponge.bottom, region: plate.surface.left, radius: 0.03, height: 0.015, weight: 2.0}
    adapted: {half: left}
  right_half:
    kind: preference
    description: the user wants only the right half wiped
    feedback:
      - wipe the right half
      - only clean the right side of the plate
      - just the right half please
      - do the right part only
      - stay on the right half of the plate
    coordination: uni_r
    intent:
      kind: all
      of:
        - {kind: stays_over, point: sponge.bottom, region: plate.surface.right, height: 0.015, tol: 0.03}
        - {kind: covers, point: sponge.bottom, region: plate.surface.right, share: 0.8, radius: 0.03, height: 0.015}
    objective:
      coordination: uni_r
      rationale: the same wiping, restricted to the right half
      terms:
        - {kind: stay_in_region, point: sponge.bottom, region: plate.surface.right, when: all, weight: 2.0}
        - {kind: coverage, point: sponge.bottom, region: plate.surface.right, radius: 0.03, height: 0.015, weight: 2.0}
    adapted: {half: right}
  far_half:
    kind: preference
    description: the user wants only the far half wiped
    feedback:
      - wipe the far half
      - only the back part of the plate
      - clean the half away from me
      - just the far side please
      - do the back half only
    coordination: uni_r
    intent:
      kind: all
      of:
        - {kind: stays_over, point: sponge.bottom, region: plate.surface.far, height: 0.015, tol: 0.03}
        - {kind: covers, point: sponge.bottom, region: plate.surface.far, share: 0.8, radius: 0.03, height: 0.015}
    objective:
      coordination: uni_r
      rationale: the same wiping, restricted to the far half
      terms:
        - {kind: stay_in_region, point: sponge.bottom, region: plate.surface.far, when: all, weight: 2.0}
        - {kind: coverage, point: sponge.bottom, region: plate.surface.far, radius: 0.03, height: 0.015, weight: 2.0}
    adapted: {half: far}
