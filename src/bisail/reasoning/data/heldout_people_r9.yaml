# Held-out phrasings, round 9 (issue 14): written blind, by a helper that never saw the offline reasoner,
# its word lists, prompts or earlier rounds, from the tasks' variation files and the Objective schema only.
# Conventions: world frame x forward, y left, z up. Left = +y, right = -y, forward = +x = away from the
# person; the person stands behind the robot at -x, facing the same way, so "toward me" / "my side" /
# "nearer to me" is backward (-x), "away from me" / "the back of the burner" is forward (+x), and the
# person's left and right are the robot's left and right ("your right" = "my right" = right). A "right"
# that is not a side ("right there", "right up top", "that's right") names no direction. Unstated
# distances are 0.05 m, except where a named place fixes them (the left end of the shelf: the 0.1 m of
# the left_side variation). Carrying tasks are sym; in the asymmetric tasks a change of only the tool's
# motion is uni_r, moving the held object (plate.center, or the end effector `left` where the held
# object has no held point: carrot, stir-fry pan, steak pan) with the tool following is asym_l, every
# step moved (when: all). Two offsets on one point would fight (each penalises the other's delta), so a
# request for two shifts of the same motion is one offset along the summed vector. Explicit objectives
# use only names that the task's yaml objectives use and are scored in the nominal scene.
version: 1
items:
  # ---------------------------------------------------------------- bowl_shelve (sym)
  - {task: bowl_shelve, variation: tall_bowl, pattern: held_object, feedback: "whoa, this bowl is way deeper than the other one, its bottom sits lower in your grip so you'll jam it into the board — stop a little higher"}
  - {task: bowl_shelve, variation: short_bowl, pattern: held_object, feedback: "this dish is pretty shallow, you're letting go of it while it's still hovering, take it the rest of the way down"}
  - {task: bowl_shelve, variation: ladle_in_bowl, pattern: held_object, feedback: "theres a ladle standing up in the bowl, it won't clear the board above the bottom shelf... so go for the upper one instead"}
  - {task: bowl_shelve, variation: cup_on_shelf, pattern: deixis, feedback: "stop nearer to me, somebody left a mug at the back of that shelf"}
  - {task: bowl_shelve, variation: top_shelf, pattern: deixis, feedback: "put it right up at the very top, on the highest board"}
  - {task: bowl_shelve, variation: left_side, pattern: deixis, feedback: "same shelf but over on my left, thanks"}
  - {task: bowl_shelve, variation: right_side, pattern: negation, feedback: "no, no, not the left end of the shlef... the opposite end"}
  - {task: bowl_shelve, variation: lamp_above, pattern: negation, feedback: "don't swing it up so high on the way over, you'll clip that light hanging there"}
  - {task: bowl_shelve, variation: top_shelf, pattern: negation, feedback: "anywhere but the bottom shelf please"}
  - {task: bowl_shelve, pattern: amount, amount: 0.05, feedback: "scoot it left by, um, five centimetres? yeah, five", objective: {coordination: sym, terms: [{kind: offset, point: bowl.center, direction: left, distance: 0.05, weight: 2.0}, {kind: reach, point: bowl.center, target: shelf.lower.space, when: end}]}}
  - {task: bowl_shelve, pattern: amount, amount: 0.05, feedback: "can you set it down two inches more to the right than you normally do", objective: {coordination: sym, terms: [{kind: offset, point: bowl.center, direction: right, distance: 0.05, weight: 2.0}, {kind: reach, point: bowl.center, target: shelf.lower.space, when: end}]}}
  - {task: bowl_shelve, pattern: amount, amount: 0.03, feedback: "leave it 30 mm closer to me than that, nearer the front lip", objective: {coordination: sym, terms: [{kind: offset, point: bowl.center, direction: backward, distance: 0.03, weight: 2.0}, {kind: reach, point: bowl.center, target: shelf.lower.space, when: end}]}}
  - {task: bowl_shelve, variation: vase_in_path, pattern: vocabulary, feedback: "the blue flower jug is smack in your route, hop the dish over it on the way to the rack"}
  - {task: bowl_shelve, variation: carry_higher, pattern: vocabulary, feedback: "hoist the dish up more while you're ferrying it across to the rack"}
  - {task: bowl_shelve, pattern: multi_clause, feedback: "carry it up higher on the way, and then leave it at the left end of the shelf", objective: {coordination: sym, terms: [{kind: pass_above, point: bowl.center, height: 0.27, weight: 2.0}, {kind: reach, point: bowl.center, target: shelf.lower.left, when: end, weight: 2.0}, {kind: offset, point: bowl.center, direction: left, distance: 0.1}]}}
  - {task: bowl_shelve, pattern: language, refuse: fr, feedback: "Pose le bol sur l'étagère du haut, s'il te plaît."}
  # ---------------------------------------------------------------- pot_place (sym)
  - {task: pot_place, variation: tall_pot, pattern: held_object, feedback: "careful, this stockpot is a lot taller, the base hangs way down under the handles so stop short of the burner"}
  - {task: pot_place, variation: short_pot, pattern: held_object, feedback: "this one's a squat little pot, you keep letting go while it's still up in the air, set it all the way down"}
  - {task: pot_place, variation: full_pot, pattern: held_object, feedback: "it's brimming with stock, keep it low and level the whole way or it's going to slosh"}
  - {task: pot_place, variation: back_of_burner, pattern: deixis, feedback: "a bit further away from me on that burner pls, its right on the front lip"}
  - {task: pot_place, variation: right_burner, pattern: deixis, feedback: "use the burner over on your right hand side"}
  - {task: pot_place, pattern: deixis, feedback: "bring it toward my side of the burner a little", objective: {coordination: sym, terms: [{kind: offset, point: pot.center, direction: backward, distance: 0.05, weight: 2.0}, {kind: reach, point: pot.center, target: burner.left.space, when: end}]}}
  - {task: pot_place, variation: pan_on_burner, pattern: negation, feedback: "not that ring, there's already a frying pan sitting on it, use the free one"}
  - {task: pot_place, variation: right_burner, pattern: negation, feedback: "no, the other one. the other burner"}
  - {task: pot_place, variation: range_hood, pattern: negation, feedback: "don't hoist it so high, that extractor hood hangs real low over the front"}
  - {task: pot_place, variation: back_of_burner, pattern: amount, amount: 0.04, feedback: "push it about four centimetres further back on the burner"}
  - {task: pot_place, pattern: amount, amount: 0.038, feedback: "an inch — no, an inch and a half — to the left, on the same burner", objective: {coordination: sym, terms: [{kind: offset, point: pot.center, direction: left, distance: 0.038, weight: 2.0}, {kind: reach, point: pot.center, target: burner.left.space, when: end}]}}
  - {task: pot_place, pattern: amount, amount: 0.0127, feedback: "nudge it half an inch to the right", objective: {coordination: sym, terms: [{kind: offset, point: pot.center, direction: right, distance: 0.0127, weight: 2.0}, {kind: reach, point: pot.center, target: burner.left.space, when: end}]}}
  - {task: pot_place, variation: kettle_in_path, pattern: vocabulary, feedback: "the teapot's between you and the hob, lift the casserole up over the top of it"}
  - {task: pot_place, variation: right_burner, pattern: vocabulary, feedback: "could you pop it on the right-hand ring of the cooktop instead"}
  - {task: pot_place, pattern: multi_clause, feedback: "carry it higher, and put it down on the burner on the right, not the usual one", objective: {coordination: sym, terms: [{kind: pass_above, point: pot.center, height: 0.3, weight: 2.0}, {kind: reach, point: pot.center, target: burner.right.space, when: end, weight: 2.0}, {kind: reach, point: pot.bottom, target: burner.right, when: end, tolerance: 0.02}]}}
  - {task: pot_place, pattern: language, refuse: de, feedback: "Stell den Topf bitte auf die rechte Herdplatte."}
  # ---------------------------------------------------------------- plate_wiping (left holds the plate, right wipes)
  - {task: plate_wiping, variation: big_plate, pattern: held_object, feedback: "this plate is way wider than usual, you're leaving the whole outer ring dirty"}
  - {task: plate_wiping, variation: small_plate, pattern: held_object, feedback: "it's only a little saucer in your hand, you keep running the sponge off it into thin air"}
  - {task: plate_wiping, pattern: held_object, feedback: "hold the plate up a bit higher while you scrub it", objective: {coordination: asym_l, terms: [{kind: offset, point: plate.center, direction: up, distance: 0.05, when: all, weight: 2.0}]}}
  - {task: plate_wiping, variation: far_half, pattern: deixis, feedback: "only scrub the part of the plate that's farthest from where i'm standing"}
  - {task: plate_wiping, variation: faucet_above, pattern: deixis, feedback: "the tap sticks out over the back edge, so stay on my side of the plate"}
  - {task: plate_wiping, variation: left_half, pattern: deixis, feedback: "right, ok, just the left half this time"}
  - {task: plate_wiping, variation: knife_on_plate, pattern: negation, feedback: "dont go anywhere near that knife lying on there, leave its half alone"}
  - {task: plate_wiping, variation: cup_on_plate, pattern: negation, feedback: "no, skip the half with the mug on it, don't knock it over"}
  - {task: plate_wiping, variation: right_half, pattern: negation, feedback: "anything but the left side, i already did that bit"}
  - {task: plate_wiping, pattern: amount, amount: 0.04, feedback: "hold the plate about 4 cm closer to me while you wipe", objective: {coordination: asym_l, terms: [{kind: offset, point: plate.center, direction: backward, distance: 0.04, when: all, weight: 2.0}]}}
  - {task: plate_wiping, pattern: amount, amount: 0.0254, feedback: "can you hold the plate an inch lower", objective: {coordination: asym_l, terms: [{kind: offset, point: plate.center, direction: down, distance: 0.0254, when: all, weight: 2.0}]}}
  - {task: plate_wiping, pattern: amount, amount: 0.03, feedback: "shift the plate to the left, sorry, to the right, three centimetres, then wipe like normal", objective: {coordination: asym_l, terms: [{kind: offset, point: plate.center, direction: right, distance: 0.03, when: all, weight: 2.0}]}}
  - {task: plate_wiping, variation: long_platter, pattern: vocabulary, feedback: "it's the long skinny serving dish, get both far ends too, not only the middle bit"}
  - {task: plate_wiping, variation: left_half, pattern: vocabulary, feedback: "just do the left bit of the dish with the scrubber"}
  - {task: plate_wiping, pattern: multi_clause, feedback: "give the whole thing a proper going-over, right to the edges, and pick the sponge up off it when you're done", objective: {coordination: uni_r, terms: [{kind: coverage, point: sponge.bottom, region: plate.surface, radius: 0.03, height: 0.015, weight: 3.0}, {kind: offset, point: sponge.bottom, direction: up, distance: 0.05, when: end}]}}
  - {task: plate_wiping, pattern: language, refuse: ko, feedback: "접시 왼쪽 절반만 닦아 주세요."}
  # ---------------------------------------------------------------- vegetable_cutting (left holds the carrot, right cuts; the tip is at -y, to the right)
  - {task: vegetable_cutting, variation: thick_carrot, pattern: held_object, feedback: "that carrot's a chunky one, your blade is stopping short, slice right down to the wood"}
  - {task: vegetable_cutting, variation: short_carrot, pattern: held_object, feedback: "it's a stubby little carrot, your second slice is missing it completely"}
  - {task: vegetable_cutting, pattern: held_object, feedback: "slide the carrot a bit toward me before you cut", objective: {coordination: asym_l, terms: [{kind: offset, point: left, direction: backward, distance: 0.05, when: all, weight: 2.0}]}}
  - {task: vegetable_cutting, variation: second_carrot, pattern: deixis, feedback: "keep the knife toward me, there's another carrot lying just behind this one"}
  - {task: vegetable_cutting, variation: thin_slices, pattern: deixis, feedback: "right — thinner, much thinner pieces please"}
  - {task: vegetable_cutting, variation: near_tip, pattern: deixis, feedback: "take your slices off the end over on your right side"}
  - {task: vegetable_cutting, variation: second_carrot, pattern: negation, feedback: "not the carrot behind it!! only the one you're holding"}
  - {task: vegetable_cutting, variation: thick_slices, pattern: negation, feedback: "not such skinny slices, make em chunkier"}
  - {task: vegetable_cutting, variation: peeler_on_board, pattern: negation, feedback: "there's a peeler right where you cut, come down further along the carrot instead of there"}
  - {task: vegetable_cutting, variation: thick_slices, pattern: amount, amount: 0.02, feedback: "make the slices two centimetres thicker"}
  - {task: vegetable_cutting, pattern: amount, amount: 0.025, feedback: "shift both cuts an inch toward the tip", objective: {coordination: uni_r, terms: [{kind: offset, point: knife.edge, direction: right, distance: 0.025, when: all, weight: 2.0}, {kind: reach, point: knife.edge, target: board.top, when: any, tolerance: 0.006}]}}
  - {task: vegetable_cutting, variation: thin_slices, pattern: amount, amount: 0.012, feedback: "bring the second cut 12 mm closer to the first one"}
  - {task: vegetable_cutting, variation: jar_beside, pattern: vocabulary, feedback: "watch the little herb pot next to your first slice, cut further along"}
  - {task: vegetable_cutting, variation: thin_carrot, pattern: vocabulary, feedback: "skinny veg today, you're gouging the chopping block, ease off"}
  - {task: vegetable_cutting, pattern: multi_clause, feedback: "thicker slices, and mind you don't chop into the board", objective: {coordination: uni_r, terms: [{kind: offset, point: knife.edge, direction: right, distance: 0.02, weight: 2.0}, {kind: keep_away, point: knife.edge, obstacle: board, margin: 0.002}, {kind: reach, point: knife.edge, target: board.top, when: any, tolerance: 0.006}]}}
  - {task: vegetable_cutting, pattern: language, refuse: el, feedback: "Κόψε πιο λεπτές φέτες, σε παρακαλώ."}
  # ---------------------------------------------------------------- stir_fry (left holds the pan, right stirs)
  - {task: stir_fry, variation: small_pan, pattern: held_object, feedback: "the pan you're holding is tiny, keep the spatula inside it, you're scraping over the lip"}
  - {task: stir_fry, pattern: held_object, feedback: "hold the pan up a little higher while you stir", objective: {coordination: asym_l, terms: [{kind: offset, point: left, direction: up, distance: 0.05, when: all, weight: 2.0}]}}
  - {task: stir_fry, pattern: held_object, feedback: "can you hold the pan a touch more to the left", objective: {coordination: asym_l, terms: [{kind: offset, point: left, direction: left, distance: 0.05, when: all, weight: 2.0}]}}
  - {task: stir_fry, variation: near_side, pattern: deixis, feedback: "stay on my side of the pan while you stir"}
  - {task: stir_fry, variation: lid_far, pattern: deixis, feedback: "the lid's propped over the far edge, keep your stirring toward me"}
  - {task: stir_fry, variation: left_side, pattern: deixis, feedback: "yeah that's right, but only on the left side of the pan"}
  - {task: stir_fry, variation: tongs_right, pattern: negation, feedback: "don't bash the tongs, stay off that half"}
  - {task: stir_fry, variation: right_side, pattern: negation, feedback: "no, the other side of the pan — not the left"}
  - {task: stir_fry, variation: more_food, pattern: negation, feedback: "don't shove the spatula so deep, there's way more food in there now"}
  - {task: stir_fry, variation: more_food, pattern: amount, amount: 0.025, feedback: "stir about an inch higher, the pan's much fuller"}
  - {task: stir_fry, pattern: amount, amount: 0.038, feedback: "hold the pan an inch and a half closer to me", objective: {coordination: asym_l, terms: [{kind: offset, point: left, direction: backward, distance: 0.038, when: all, weight: 2.0}]}}
  - {task: stir_fry, pattern: amount, amount: 0.01, feedback: "lift the spatula a centimetre, it's digging in", objective: {coordination: uni_r, terms: [{kind: offset, point: spatula.tip, direction: up, distance: 0.01, when: all, weight: 2.0}, {kind: coverage, point: spatula.tip, region: pan.surface, radius: 0.03, height: 0.015}]}}
  - {task: stir_fry, variation: big_pan, pattern: vocabulary, feedback: "it's the big wok today, get the spoon out round the edges too"}
  - {task: stir_fry, variation: egg_left, pattern: vocabulary, feedback: "there's a sunny side up over on the left, don't pop the yolk, stir the other bit"}
  - {task: stir_fry, pattern: multi_clause, feedback: "do the left side, and then the front part as well", objective: {coordination: uni_r, terms: [{kind: coverage, point: spatula.tip, region: pan.surface.left, radius: 0.03, height: 0.015}, {kind: coverage, point: spatula.tip, region: pan.surface.near, radius: 0.03, height: 0.015}]}}
  - {task: stir_fry, pattern: language, refuse: cs, feedback: "Míchej prosím jen levou stranu pánve."}
  # ---------------------------------------------------------------- steak_flip (left holds the pan, right flips)
  - {task: steak_flip, variation: big_steak, pattern: held_object, feedback: "that's a massive slab, it keeps ending up against the back rim, start the flip nearer to me"}
  - {task: steak_flip, variation: thick_steak, pattern: held_object, feedback: "this cut is really thick, it needs more air to roll over, take it up higher first"}
  - {task: steak_flip, pattern: held_object, feedback: "hold the pan a little lower", objective: {coordination: asym_l, terms: [{kind: offset, point: left, direction: down, distance: 0.05, when: all, weight: 2.0}]}}
  - {task: steak_flip, variation: near_side, pattern: deixis, feedback: "flip it onto my side of the pan"}
  - {task: steak_flip, pattern: deixis, feedback: "ok so that was fine but could you maybe flip it a bit further away from me, like toward the back of the pan", objective: {coordination: uni_r, terms: [{kind: offset, point: right, direction: forward, distance: 0.05, when: all, weight: 2.0}]}}
  - {task: steak_flip, variation: small_pan, pattern: deixis, feedback: "small pan, so aim right for the middle"}
  - {task: steak_flip, variation: sauce_spot, pattern: negation, feedback: "not into the sauce puddle! over to the left of it"}
  - {task: steak_flip, variation: hood_above, pattern: negation, feedback: "don't lift the spatula so high, there's an extractor fan just above"}
  - {task: steak_flip, variation: shaker_in_pan, pattern: negation, feedback: "instead of dropping it on the salt shaker, land it closer to me"}
  - {task: steak_flip, variation: near_side, pattern: amount, amount: 0.06, feedback: "land it six centimetres closer to me"}
  - {task: steak_flip, variation: left_side, pattern: amount, amount: 0.05, feedback: "flip it roughly 2 inches to the left"}
  - {task: steak_flip, pattern: amount, amount: 0.03, feedback: "flip it thirty millimetres further right, please", objective: {coordination: uni_r, terms: [{kind: offset, point: right, direction: right, distance: 0.03, when: all, weight: 2.0}]}}
  - {task: steak_flip, variation: keep_low, pattern: vocabulary, feedback: "the oil's spitting everywhere, keep the turner down near the skillet"}
  - {task: steak_flip, variation: right_side, pattern: vocabulary, feedback: "chuck the meat onto the right half of the skillet"}
  - {task: steak_flip, pattern: multi_clause, feedback: "land it closer to me and a bit to the left", objective: {coordination: uni_r, terms: [{kind: offset, point: right, direction: [-1.0, 1.0, 0.0], distance: 0.071, when: all, weight: 2.0}]}}
  - {task: steak_flip, pattern: language, refuse: hu, feedback: "Kérlek, fordítsd a steaket a serpenyő bal oldalára."}
