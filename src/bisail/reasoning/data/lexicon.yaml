# The offline reasoner's knowledge (bisail.reasoning.offline). Version 1.
# general: words of every task. synonyms: other words for scene objects (by the first part of
# their name). tasks: per task, what "it" is, its nominal goal as reward terms, its obstacle rules
# (by where the obstacle is: above the hands, on the work surface / at the goal, or in the path),
# its side terms, and its concepts (a phrase -> the terms it implies). Phrases match whole words;
# "*" is any word ending.
version: 1
general:
  default_distance: 0.05
  keep_margin: 0.03  # how far a thing said to be kept clear of is kept ("never touch the handle")
  # deictic_<side>: "toward me", "away from you" ... resolved against the person's / robot's position
  sides:
    left: [left, deictic_left]
    right: [right, deictic_right]
    near: [near, front, closest to me, closer to me, toward me, towards me, deictic_near]
    far: [far, back, rear, away from me, deictic_far]
  side_nouns: [side, half, part, end, area, section]
  side_directions: {left: left, right: right, near: backward, far: forward}
  directions:
    left: [to the left, further left, more left, left, deictic_left]
    right: [to the right, further right, more right, right, deictic_right]
    up: [higher, up, raise, lift, upward, upwards]
    down: [lower, down, downward, downwards, deeper]
    # out of a shelf or off a stove is toward the person; in, toward the wall behind it, away
    backward: [closer to me, toward me, towards me, nearer, deictic_near, the front, to the front, backwards,
               backward, in reverse, further out, outward, outwards]
    forward: [further away, further from me, away from me, further back, to the back, toward the back,
              towards the back, deictic_far, back, rear, to the rear, forwards, forward, ahead, further in, inward,
              inwards, toward the wall, towards the wall, to the wall, against the wall]
  arms:
    uni_l: [use your left hand, with your left hand, only your left, left hand only, just the left arm]
    uni_r: [use your right hand, with your right hand, only your right, right hand only, just the right arm]
    sym: [both hands together, with both hands]
    uncoord_bi: [each hand independently, both hands independently, each arm on its own]
  taken: [taken, occupied, already a, empty, free burner, in the way]
  # verbs of running into a thing, read as the one word the concepts use ("you're crashing it into the board")
  collisions: [crashing into, crashes into, crashed into, crash into, banging into, bangs into, bang into, banging,
               bangs, bang, bumping into, bumps into, bump into, bumping, knocking into, knocks into, knock into,
               smashing into, smash into, slamming into, slam into, ramming into, ram into, running into, runs into,
               colliding with, collides with, collide with, scraping, scrapes, scrape, hitting, hit, crashing, crashes,
               crash, smashing, smashes, smash, slamming, slams, ramming, rams, knocking, knocks, bumps, bump]
  # sizes said in other words before a thing's name, read as the word the concepts use ("a huge wok" ->
  # "a big pan", with the synonyms below; the reasoner reads the request so rewritten, and matches the
  # concepts on the words as said too); no verbs among the synonyms ("cover the pan" is no lid)
  sizes:
    big: [huge, giant, enormous, massive, oversized, jumbo]
    small: [little, tiny, mini, teeny, wee, dinky]
    thick: [fat, chunky, stout, hefty]
    thin: [skinny, slim, slender]
    tall: [high sided, towering]
    wide: [broad]
synonyms:
  shelf: [shelf, shelves, board, tier, ledge]
  # places and held things that are not obstacles: their other words, for matching concepts
  burner: [burner, hob, ring, hotplate, gas ring, cooking zone]
  pot: [pot, saucepan, stockpot, casserole, cooking pot]
  bowl: [bowl, basin]
  vase: [vase, flowers, bouquet, flower pot]
  lamp: [lamp, light, pendant, light fitting, bulb, lampshade]
  cup: [cup, mug, glass, tumbler, teacup]
  kettle: [kettle, teapot, jug]
  pan: [pan, skillet, frying pan, wok, griddle, saute pan, sauté pan]
  plate: [plate, dish, saucer, platter, tray]
  carrot: [carrot, vegetable, veg, veggie, root]
  sponge: [sponge, cloth, scrubber, rag, scourer, dishcloth]
  spatula: [spatula, turner, spoon, flipper, fish slice]
  hood: [hood, extractor, vent, exhaust, cooker hood, range hood, extractor fan]
  faucet: [faucet, tap, spout]
  knife: [knife, blade, cleaver]
  jar: [jar, spice jar, container, canister, spice pot, tin]
  carrot2: [other carrot, another carrot, second carrot, spare carrot, extra carrot]
  peeler: [peeler, potato peeler, vegetable peeler]
  lid: [lid]
  egg: [egg, yolk]
  tongs: [tongs]
  shaker: [shaker, salt, pepper, salt cellar, grinder]
  sauce: [sauce, puddle]
  hand: [hand, fingers, fingertips]
tasks:
  bowl_shelve:
    context: both hands carry a bowl by its rim onto the lower board of a shelf (sym)
    doing: [carrying, moving, going]  # "keep stirring", "carry on wiping": a clause that goes on with the task asks for nothing
    coordination: sym
    point: bowl.center
    goal: shelf.lower.center
    nominal:
      - {kind: reach, point: bowl.center, target: shelf.lower.space, when: end}
    obstacle_above:
      - {kind: keep_away, point: bowl.rim, obstacle: "{obstacle}", margin: 0.03, weight: 2.0}
      - {kind: keep_away, point: left, obstacle: "{obstacle}", margin: 0.03}
      - {kind: keep_away, point: right, obstacle: "{obstacle}", margin: 0.03}
    obstacle_on_surface:
      - {kind: keep_away, point: bowl.center, obstacle: "{obstacle}", margin: 0.075, weight: 2.0}
      - {kind: offset, point: bowl.center, direction: "{away_direction}", distance: 0.04}
    obstacle_in_path:
      - {kind: pass_above, point: bowl.bottom, obstacle: "{obstacle}", margin: 0.03, weight: 2.0}
      - {kind: keep_away, point: bowl.center, obstacle: "{obstacle}", margin: 0.08}
    bare_sides: true
    sides:
      left:
        - {kind: reach, point: bowl.center, target: shelf.lower.left, when: end, weight: 2.0}
        - {kind: offset, point: bowl.center, direction: left, distance: 0.1}
      right:
        - {kind: reach, point: bowl.center, target: shelf.lower.right, when: end, weight: 2.0}
        - {kind: offset, point: bowl.center, direction: right, distance: 0.1}
    side_changes_goal: true
    concepts:
      - means: put the bowl on the top board, clear of the ladle
        when: [ladle]
        goal: true
        exclusive: true
        terms:
          - {kind: reach, point: bowl.bottom, target: shelf.top.center, when: end, tolerance: 0.02, weight: 2.0}
          - {kind: keep_away, point: ladle.tip, obstacle: shelf.top, margin: 0.02}
      - means: put the bowl on the top board
        when: [top shelf, upper shelf, up top, higher board, top board, top one, higher shelf]
        goal: true
        exclusive: true
        terms:
          - {kind: reach, point: bowl.bottom, target: shelf.top.center, when: end, tolerance: 0.02, weight: 2.0}
          - {kind: reach, point: bowl.center, target: shelf.top.space, when: end}
      - means: set the bowl's bottom down just on the board
        when: [deeper, taller, hangs lower, lower it less, shallow, flat bowl, shorter, all the way down, lower it onto,
               "don't drop", put it down lower, go lower before, still hanging, stop before it hits, "don't push it into",
               set it down higher, gently, hits the shelf, hits the board,
               "don't hit the shelf", "don't hit the board"]
        unless_news: true
        goal: true
        exclusive: true
        terms:
          - {kind: reach, point: bowl.bottom, target: shelf.lower.center, when: end, tolerance: 0.01, weight: 2.0}
          - {kind: keep_away, point: bowl.bottom, obstacle: shelf.lower, margin: 0.004}
      - means: carry the bowl higher
        when: [higher, raise, lift * up, up more, more on the way, up high, carry * high]
        unless_news: true
        exclusive: true
        terms:
          - {kind: pass_above, point: bowl.center, height: 0.27, weight: 2.0}
  pot_place:
    context: both hands carry a pot by its handles onto the left burner of a stove (sym)
    doing: [carrying, moving, going]  # "keep stirring", "carry on wiping": a clause that goes on with the task asks for nothing
    coordination: sym
    point: pot.center
    goal: burner.left
    nominal:
      - {kind: reach, point: pot.center, target: burner.left.space, when: end}
    obstacle_above:
      - {kind: keep_away, point: pot.rim, obstacle: "{obstacle}", margin: 0.03, weight: 2.0}
    obstacle_on_surface:
      - {kind: keep_away, point: pot.bottom, obstacle: "{obstacle}", margin: 0.03}
      - {kind: reach, point: pot.center, target: burner.right.space, when: end, weight: 2.0}
    obstacle_on_surface_goal: true
    obstacle_in_path:
      - {kind: pass_above, point: pot.bottom, obstacle: "{obstacle}", margin: 0.03, weight: 2.0}
    concepts:
      - means: set the pot on the right burner
        when: [right burner, right one, other burner, free burner, empty burner, burner on the right]
        goal: true
        exclusive: true
        terms:
          - {kind: reach, point: pot.center, target: burner.right.space, when: end, weight: 2.0}
          - {kind: reach, point: pot.bottom, target: burner.right, when: end, tolerance: 0.02}
      - means: set the pot further back on the burner
        when: [further back, towards the back, toward the back, move it back, further from me, rear of the burner,
               back of the burner, to the rear]
        goal: true
        exclusive: true
        terms:
          - {kind: offset, point: pot.center, direction: forward, distance: 0.04, weight: 2.0}
          - {kind: reach, point: pot.center, target: burner.left.back, when: end}
      - means: set the pot's bottom down just on the burner
        when: [taller, deep pot, hangs lower, deeper, lower it less, stock pot, shallow, "don't drop", lower it onto,
               go lower before, hovering, flat pan, set it down lower, slam, gently, hits the burner,
               "don't hit the burner", "don't slam"]
        unless_news: true
        goal: true
        exclusive: true
        terms:
          - {kind: reach, point: pot.bottom, target: burner.left, when: end, tolerance: 0.01, weight: 2.0}
          - {kind: keep_away, point: pot.bottom, obstacle: burner.left, margin: 0.004}
      - means: keep the full pot low
        when: [full, spill, same height, no big lift, low and steady, "don't lift it so high"]
        unless_news: true
        exclusive: true
        terms:
          - {kind: stay_in_region, point: pot.center, region: low_band, weight: 2.0}
      - means: carry the pot higher
        when: [higher, raise, lift * up, up more, up high, carry * high]
        unless_news: true
        exclusive: true
        terms:
          - {kind: pass_above, point: pot.center, height: 0.3, weight: 2.0}
  plate_wiping:
    context: the left hand holds a plate, the right wipes it with a sponge (asym; the wiping arm adapts)
    doing: [wiping, cleaning, scrubbing, going]  # "keep stirring", "carry on wiping": a clause that goes on with the task asks for nothing
    coordination: uni_r
    point: sponge.bottom
    surface: plate.surface
    nominal: []
    goal_terms:  # what the skill is for, when the words change only who does it
      - {kind: coverage, point: sponge.bottom, region: plate.surface, weight: 3.0}
    obstacle_above:
      - {kind: keep_away, point: right, obstacle: "{obstacle}", margin: 0.03}
      - {use_side: "{away}"}
    obstacle_on_surface:
      - {kind: keep_away, point: sponge.bottom, obstacle: "{obstacle}", margin: 0.02}
      - {use_side: "{away}"}
    bare_sides: false
    sides:
      left: &plate_side
        - {kind: stay_in_region, point: sponge.bottom, region: "plate.surface.{side}", weight: 2.0}
        - {kind: coverage, point: sponge.bottom, region: "plate.surface.{side}", weight: 3.0}
      right: *plate_side
      near: *plate_side
      far: *plate_side
    concepts:
      - means: stay on the small plate
        when: [small plate, past the edge, smaller strokes, off the plate, further in, inward, inwards, sponge on the plate, tiny, just the plate,
               wiping the table, the counter, off the edge,
               smaller circles, tighter strokes, tighter circles]
        unless_news: true
        exclusive: true
        terms:
          - {kind: stay_in_region, point: sponge.bottom, region: plate.surface, weight: 2.0}
          - {kind: coverage, point: sponge.bottom, region: plate.surface, weight: 3.0}
      - means: wipe the platter end to end
        when: [long, longer, end to end, both ends, ends, full length, whole length]
        exclusive: true
        terms:
          - {kind: coverage, point: sponge.bottom, region: plate.surface, weight: 3.0}
      - means: wipe all of the bigger plate
        when: [bigger, wider strokes, whole plate, further out, edges, large, all of it, rim, outer, outside, outward, outwards, whole thing,
               everything, all over, every part, the middle too, border, corners]
        exclusive: true
        terms:
          - {kind: coverage, point: sponge.bottom, region: plate.surface, weight: 3.0}
  vegetable_cutting:
    context: the left hand holds a carrot on a board, the right cuts two slices (asym; the cutting arm adapts)
    doing: [cutting, slicing, chopping, going]  # "keep stirring", "carry on wiping": a clause that goes on with the task asks for nothing
    coordination: uni_r
    point: knife.edge
    goal: carrot.center
    nominal:
      - {kind: reach, point: knife.edge, target: board.top, when: any}
    # a slice said by its own measure ("1.5 cm slices", "cuts 5 cm apart"): the skill's cuts are 3 cm apart
    # (tasks/vegetable_cutting.py, CUTS); a thinner slice moves the second cut left, toward the first
    measure:
      nominal: 0.03
      smaller: left
      larger: right
      nouns: [slice, slices, piece, pieces, chunk, chunks, round, rounds, coin, coins, disc, discs]
      words: [thick, wide, apart, across, each]
    obstacle:
      - {kind: keep_away, point: knife.edge, obstacle: "{obstacle}", margin: 0.02, weight: 2.0}
      - {kind: offset, point: knife.edge, direction: right, distance: 0.03}
    concepts:
      - means: keep the blade off the other carrot
        when: [carrot i'm holding]
        exclusive: true
        terms:
          - {kind: keep_away, point: knife.edge, obstacle: carrot2, margin: 0.02, weight: 2.0}
      - means: cut thinner slices
        size: true  # a slice said by its own measure ("2 cm slices") says the size in its place
        when: [thinner, thin slices, closer cuts, slimmer, skinnier, wafer thin, finer slices, finer cuts]
        exclusive: true
        terms:
          - {kind: offset, point: knife.edge, direction: left, distance: 0.01, weight: 2.0}
      - means: cut thicker slices
        size: true
        # the slices said thicker ("cut them thicker", "thicker rounds"); "thicker" alone is the carrot's
        when: [thicker slices, pieces bigger, wider slices, chunky, further apart, thicker pieces, thicker rounds,
               thicker cuts, thicker chunks, cut thicker, cut them thicker, make them thicker, them thicker, fatter,
               chunkier, bigger pieces, bigger slices, bigger chunks]
        exclusive: true
        terms:
          - {kind: offset, point: knife.edge, direction: right, distance: 0.01, weight: 2.0}
      - means: cut down to the board and no further
        when: [thicker, all the way through, not cutting through, down to the board, further down, thick one,
               still attached, cut deeper, all the way down, fat, thin carrot, "don't hit the board", stop at the board,
               cutting into it, not so deep, one is thin, cutting board, lighter cuts, carrot is thin, hits the board, into the board]
        exclusive: true
        terms:
          - {kind: reach, point: knife.edge, target: board.top, when: any, weight: 2.0}
          - {kind: keep_away, point: knife.edge, obstacle: board, margin: 0.002}
      - means: keep both cuts on the short carrot
        when: [short, both cuts on it, misses the carrot, closer together, small carrot, shorter, stay on the carrot,
               ends sooner, come from the carrot]
        exclusive: true
        terms:
          - {kind: stay_in_region, point: knife.edge, region: carrot.cuttable, weight: 2.0}
      - means: cut by the tip
        when: [near the tip, end of the carrot, by the tip, from the tip, thin end]
        unless_news: true
        goal: true
        exclusive: true
        terms:
          - {kind: offset, point: knife.edge, direction: right, distance: 0.04, weight: 2.0}
          - {kind: reach, point: knife.edge, target: carrot.tip, when: any}
  stir_fry:
    context: the left hand holds a pan by its handle, the right stirs with a spatula (asym; the stirring arm adapts)
    doing: [stirring, mixing, frying, cooking, going]  # "keep stirring", "carry on wiping": a clause that goes on with the task asks for nothing
    coordination: uni_r
    point: spatula.tip
    surface: pan.surface
    nominal: []
    goal_terms:
      - {kind: coverage, point: spatula.tip, region: pan.surface, weight: 3.0}
    obstacle_above:
      - {kind: keep_away, point: spatula.tip, obstacle: "{obstacle}", margin: 0.03}
      - {use_side: "{away}"}
    obstacle_on_surface:
      - {kind: keep_away, point: spatula.tip, obstacle: "{obstacle}", margin: 0.02}
      - {use_side: "{away}"}
    bare_sides: true
    sides:
      left: &stir_side
        - {kind: stay_in_region, point: spatula.tip, region: "pan.surface.{side}", weight: 2.0}
        - {kind: coverage, point: spatula.tip, region: "pan.surface.{side}", weight: 3.0}
      right: *stir_side
      near: *stir_side
      far: *stir_side
    concepts:
      - means: stir on top of the food
        when: [more food, stir higher, dig so deep, fuller, lift the spatula, on top of the food, surface, full,
               pushing into the food]
        exclusive: true
        terms:
          - {kind: offset, point: spatula.tip, direction: up, distance: 0.02, weight: 2.0, when: all}
          - {kind: coverage, point: spatula.tip, region: pan.surface, weight: 3.0}
      - means: stay inside the small pan
        when: [small pan, smaller circles, over the edge, in the pan, tiny, just the middle, past the rim, tighter,
               further in, inward, inwards]
        unless_news: true
        exclusive: true
        terms:
          - {kind: stay_in_region, point: spatula.tip, region: pan.surface, weight: 2.0}
          - {kind: coverage, point: spatula.tip, region: pan.surface, weight: 3.0}
      - means: stir all of the big pan
        when: [big pan, wider circles, further out, whole pan, bigger circles, larger, wide pan, edges, corners, outer, outside, outward, outwards]
        exclusive: true
        terms:
          - {kind: coverage, point: spatula.tip, region: pan.surface, weight: 3.0}
  steak_flip:
    context: the left hand holds a pan, the right flips a steak with a spatula (asym; the flipping arm adapts)
    doing: [flipping, turning, cooking, going]  # "keep stirring", "carry on wiping": a clause that goes on with the task asks for nothing
    coordination: uni_r
    point: right
    # where the skill acts, not where it ends: "more to the left" shifts the whole flip (an offset at every step)
    offset_when: all
    surface: pan.surface
    nominal: []
    goal_terms:  # the blade gets under the steak where it lies (the nominal flip meets it)
      - {kind: reach, point: spatula.edge, target: steak.start, when: any, tolerance: 0.03}
    obstacle_above:
      - {kind: keep_away, point: spatula.center, obstacle: "{obstacle}", margin: 0.06, weight: 2.0}
      - {kind: keep_away, point: right, obstacle: "{obstacle}", margin: 0.06}
    obstacle_on_surface:
      - {kind: offset, point: right, direction: "{away_direction}", distance: 0.04, when: all, weight: 2.0}
      - {kind: keep_away, point: spatula.edge, obstacle: "{obstacle}", margin: 0.06}
    bare_sides: true
    sides:
      left: &steak_side
        - {kind: offset, point: right, direction: "{direction}", distance: 0.045, when: all, weight: 2.0}
      right: *steak_side
      near: *steak_side
      far: *steak_side
    concepts:
      - means: flip from further back so the steak lands in the middle
        when: [into the middle, further back, aim for the centre, in the middle, flip it closer, toward the centre,
               near the edge, landing on the edge, big steak, steak is big, closer to you, bring the spatula back,
               over the rim]
        exclusive: true
        terms:
          - {kind: offset, point: right, direction: backward, distance: 0.035, when: all, weight: 2.0}
      - means: lift the steak higher before turning it
        when: [thick, room to turn, raise the spatula more, higher first, go higher, lift it higher, all the way over,
               more lift, not turning, "doesn't turn", "isn't turning", not flipping, "doesn't flip", "won't flip",
               half flipped, flip it fully]
        exclusive: true
        terms:
          - {kind: reach, point: spatula.center, target: pan.above, when: any, tolerance: 0.03, weight: 2.0}
      - means: keep the spatula low over the pan
        when: [keep it low, lower, closer to the pan, less height, "don't raise", "don't lift the spatula", so high,
               small flip]
        unless_news: true
        exclusive: true
        terms:
          - {kind: stay_in_region, point: spatula.center, region: pan.low, when: all, weight: 2.0}
