# Held-out phrasings, round 7 (issue 14): written blind, by a helper that never saw the offline reasoner,
# its word lists, prompts or earlier rounds, from the tasks' variation files and the Objective schema only.
# Conventions: Left = +y, forward = +x = away from the person; the person stands behind the robot at -x
# and faces the same way, so "toward me" / "my side" / "nearer me" is backward and "my left" is left;
# "further back" on a burner or shelf is forward. Unstated distances are 0.05 m.
# Carrying tasks (bowl_shelve, pot_place) are sym: "move the bowl/pot" changes where the carried object ends
# (offset with when: end). In the asym tasks the left hand holds the plate/carrot/pan and the right uses the
# tool: a tool-only change is uni_r; moving the held object (the tool following it) is asym_l, an offset of
# the held point (plate.center) or of the left end effector (left: no carrot or pan held point exists) with
# when: all (the same work done elsewhere). In vegetable_cutting "toward the tip" is right (-y), the
# holding hand being at the +y end; in steak_flip the steak lands past the blade, so landing nearer the
# person is a backward offset of the right hand.
# An item with a variation takes that variation's annotated objective (and scene) as its answer; items with
# an objective use the nominal scene. amount: the stated distance in metres (inches converted).
# "right" that is not a side: "all right", "that's right", "right there/on it/over".
version: 1
items:
  - {task: bowl_shelve, variation: carry_higher, pattern: held_object, feedback: "Keep the bowl up higher as you bring it across, then put it on the shelf like before."}
  - {task: bowl_shelve, variation: short_bowl, pattern: held_object, feedback: "That's a low little bowl, so keep lowering it until it's really sitting on the wood."}
  - {task: bowl_shelve, variation: tall_bowl, pattern: held_object, feedback: "Hold it up a touch when you set it down, this bowl's deep and the bottom sticks out further."}
  - {task: bowl_shelve, variation: top_shelf, pattern: deixis, feedback: "All right, this one lives up on the higher board."}
  - {task: bowl_shelve, variation: left_side, pattern: deixis, feedback: "Put it down at the end of the lower shelf on my left."}
  - {task: bowl_shelve, variation: cup_on_shelf, pattern: deixis, feedback: "Someone's mug is already sitting deep on that shelf, so stop short and leave the bowl on my side of it."}
  - {task: bowl_shelve, variation: top_shelf, pattern: negation, feedback: "Anywhere but the bottom board, take it up a level."}
  - {task: bowl_shelve, variation: lamp_above, pattern: negation, feedback: "Don't swing the bowl up so high, that light is hanging right over the path."}
  - {task: bowl_shelve, variation: right_side, pattern: negation, feedback: "Instead of the middle of the shelf, set it down at the right-hand end."}
  - {task: bowl_shelve, variation: left_side, pattern: amount, amount: 0.1, feedback: "Shift it ten centimetres to the left before you put it down."}
  - {task: bowl_shelve, variation: right_side, pattern: amount, amount: 0.1016, feedback: "Put it about four inches to the right of where you usually leave it."}
  - {task: bowl_shelve, pattern: amount, amount: 0.03, feedback: "Keep it on the lower shelf but set it 30 mm nearer the front edge.", objective: {coordination: sym, terms: [{kind: offset, point: bowl.center, direction: backward, distance: 0.03, weight: 2.0}, {kind: reach, point: bowl.center, target: shelf.lower.space, when: end}]}}
  - {task: bowl_shelve, variation: vase_in_path, pattern: vocabulary, feedback: "There's a jug of flowers on the counter in your way, take the dish up and over it."}
  - {task: bowl_shelve, variation: ladle_in_bowl, pattern: vocabulary, feedback: "The serving spoon is standing up in it, so use the upper rack where it has headroom."}
  - {task: bowl_shelve, pattern: multi_clause, feedback: "Carry it a bit higher on the way over, and leave it at the right-hand end of the shelf.", objective: {coordination: sym, terms: [{kind: pass_above, point: bowl.center, height: 0.27, weight: 2.0}, {kind: reach, point: bowl.center, target: shelf.lower.right, when: end, weight: 2.0}, {kind: offset, point: bowl.center, direction: right, distance: 0.1}]}}
  - {task: bowl_shelve, pattern: language, refuse: de, feedback: "Stell die Schüssel bitte ganz oben ins Regal."}
  - {task: pot_place, variation: carry_higher, pattern: held_object, feedback: "Lift the pot up more while you're moving it over to the stove."}
  - {task: pot_place, variation: full_pot, pattern: held_object, feedback: "It's full right to the top, so keep the pot down low and steady the whole way."}
  - {task: pot_place, variation: tall_pot, pattern: held_object, feedback: "That's the tall one, bring the pot down less or its base will hit the burner."}
  - {task: pot_place, variation: back_of_burner, pattern: deixis, feedback: "Set it down a little further away from me on that burner."}
  - {task: pot_place, variation: right_burner, pattern: deixis, feedback: "All right, this time the burner on my right."}
  - {task: pot_place, pattern: deixis, feedback: "Leave it a bit nearer to me on that same burner.", objective: {coordination: sym, terms: [{kind: offset, point: pot.center, direction: backward, distance: 0.05, weight: 2.0}, {kind: reach, point: pot.center, target: burner.left.space, when: end}]}}
  - {task: pot_place, variation: pan_on_burner, pattern: negation, feedback: "Not that burner, a frying pan is already sitting on it."}
  - {task: pot_place, variation: range_hood, pattern: negation, feedback: "Don't bring the pot anywhere near the hood, keep well under it as you go."}
  - {task: pot_place, variation: right_burner, pattern: negation, feedback: "Instead of the left burner, use the one on the right."}
  - {task: pot_place, variation: back_of_burner, pattern: amount, amount: 0.04, feedback: "Push it roughly four centimetres toward the back of the burner."}
  - {task: pot_place, pattern: amount, amount: 0.038, feedback: "Put it down an inch and a half to the left of your usual spot, same burner.", objective: {coordination: sym, terms: [{kind: offset, point: pot.center, direction: left, distance: 0.038, weight: 2.0}, {kind: reach, point: pot.center, target: burner.left.space, when: end}]}}
  - {task: pot_place, pattern: amount, amount: 0.05, feedback: "Keep it on that burner but shift it 5 cm to the right.", objective: {coordination: sym, terms: [{kind: offset, point: pot.center, direction: right, distance: 0.05, weight: 2.0}, {kind: reach, point: pot.center, target: burner.left.space, when: end}]}}
  - {task: pot_place, variation: kettle_in_path, pattern: vocabulary, feedback: "The jug is standing between you and the cooktop, hoist the pot over it."}
  - {task: pot_place, variation: pan_on_burner, pattern: vocabulary, feedback: "The skillet's already on that hob, use the free ring."}
  - {task: pot_place, pattern: multi_clause, feedback: "Carry it higher than usual and put it on the right-hand burner.", objective: {coordination: sym, terms: [{kind: pass_above, point: pot.center, height: 0.3, weight: 2.0}, {kind: reach, point: pot.center, target: burner.right.space, when: end, weight: 2.0}, {kind: reach, point: pot.bottom, target: burner.right, when: end, tolerance: 0.02}]}}
  - {task: pot_place, pattern: language, refuse: fr, feedback: "Pose la casserole sur le feu de droite, s'il te plaît."}
  - {task: plate_wiping, pattern: held_object, feedback: "Hold the plate up a bit higher while you wipe it.", objective: {coordination: asym_l, terms: [{kind: offset, point: plate.center, direction: up, distance: 0.05, when: all, weight: 2.0}]}}
  - {task: plate_wiping, pattern: held_object, feedback: "Move the plate a little to the right and clean it there.", objective: {coordination: asym_l, terms: [{kind: offset, point: plate.center, direction: right, distance: 0.05, when: all, weight: 2.0}]}}
  - {task: plate_wiping, pattern: held_object, feedback: "Bring the plate down a bit lower, you're holding it too high.", objective: {coordination: asym_l, terms: [{kind: offset, point: plate.center, direction: down, distance: 0.05, when: all, weight: 2.0}]}}
  - {task: plate_wiping, variation: far_half, pattern: deixis, feedback: "Only the half of the plate that's farther from where I'm standing."}
  - {task: plate_wiping, pattern: deixis, feedback: "Just wipe the bit nearest to me.", objective: {coordination: uni_r, terms: [{kind: stay_in_region, point: sponge.bottom, region: plate.surface.near, when: all, weight: 2.0}, {kind: coverage, point: sponge.bottom, region: plate.surface.near, radius: 0.03, height: 0.015, weight: 2.0}]}}
  - {task: plate_wiping, variation: right_half, pattern: deixis, feedback: "All right, now only the right-hand half."}
  - {task: plate_wiping, variation: big_plate, pattern: negation, feedback: "Don't leave the outer ring dirty, this serving plate is much bigger."}
  - {task: plate_wiping, variation: knife_on_plate, pattern: negation, feedback: "Keep off the right-hand side, there's a knife lying across it."}
  - {task: plate_wiping, variation: small_plate, pattern: negation, feedback: "Never let the sponge slide off the edge, it's a tiny dish."}
  - {task: plate_wiping, pattern: amount, amount: 0.02, feedback: "Shift the plate two centimetres to the left while you clean it.", objective: {coordination: asym_l, terms: [{kind: offset, point: plate.center, direction: left, distance: 0.02, when: all, weight: 2.0}]}}
  - {task: plate_wiping, pattern: amount, amount: 0.0254, feedback: "Hold the plate an inch further away from me while you wipe.", objective: {coordination: asym_l, terms: [{kind: offset, point: plate.center, direction: forward, distance: 0.0254, when: all, weight: 2.0}]}}
  - {task: plate_wiping, pattern: amount, amount: 0.03, feedback: "Move your strokes 3 cm to the right.", objective: {coordination: uni_r, terms: [{kind: offset, point: sponge.bottom, direction: right, distance: 0.03, when: all, weight: 2.0}]}}
  - {task: plate_wiping, variation: long_platter, pattern: vocabulary, feedback: "It's one of those long oval serving dishes, run the scourer along its full length."}
  - {task: plate_wiping, variation: faucet_above, pattern: vocabulary, feedback: "The mixer spout pokes out above the back of that dish, so give only the nearer half a scrub."}
  - {task: plate_wiping, variation: cup_on_plate, pattern: multi_clause, feedback: "Clean just the right half, and keep the sponge clear of that cup."}
  - {task: plate_wiping, pattern: language, refuse: es, feedback: "Limpia solo la mitad izquierda del plato, por favor."}
  - {task: vegetable_cutting, pattern: held_object, feedback: "Slide the carrot a little further away from me on the board before you cut.", objective: {coordination: asym_l, terms: [{kind: offset, point: left, direction: forward, distance: 0.05, when: all, weight: 2.0}]}}
  - {task: vegetable_cutting, pattern: held_object, feedback: "Hold the carrot a bit more to the left on the board and cut it there.", objective: {coordination: asym_l, terms: [{kind: offset, point: left, direction: left, distance: 0.05, when: all, weight: 2.0}]}}
  - {task: vegetable_cutting, pattern: held_object, feedback: "Move the carrot over to the right a little, then slice it.", objective: {coordination: asym_l, terms: [{kind: offset, point: left, direction: right, distance: 0.05, when: all, weight: 2.0}]}}
  - {task: vegetable_cutting, variation: near_tip, pattern: deixis, feedback: "Cut your slices from the end that's on my right."}
  - {task: vegetable_cutting, variation: thin_slices, pattern: deixis, feedback: "That's right, just make them thinner."}
  - {task: vegetable_cutting, variation: short_carrot, pattern: deixis, feedback: "It's a stubby one, so keep both cuts right on it."}
  - {task: vegetable_cutting, variation: thin_carrot, pattern: negation, feedback: "Don't gouge the board, this carrot is skinny and you're going too deep."}
  - {task: vegetable_cutting, variation: second_carrot, pattern: negation, feedback: "That second carrot isn't for cutting, never let the blade drift onto it."}
  - {task: vegetable_cutting, variation: thick_slices, pattern: negation, feedback: "These are too thin, don't cut them so close together."}
  - {task: vegetable_cutting, variation: thick_slices, pattern: amount, amount: 0.02, feedback: "Put the second cut two centimetres further from the first one."}
  - {task: vegetable_cutting, variation: thin_slices, pattern: amount, amount: 0.0127, feedback: "Put the second cut half an inch closer to the first."}
  - {task: vegetable_cutting, pattern: amount, amount: 0.015, feedback: "Shift both cuts 15 mm toward the tip.", objective: {coordination: uni_r, terms: [{kind: offset, point: knife.edge, direction: right, distance: 0.015, when: all, weight: 2.0}, {kind: reach, point: knife.edge, target: board.top, when: any, tolerance: 0.006}]}}
  - {task: vegetable_cutting, variation: peeler_on_board, pattern: vocabulary, feedback: "There's a scraper gadget on the chopping block where you'd cut first, do the slices nearer the pointy end."}
  - {task: vegetable_cutting, variation: thick_carrot, pattern: vocabulary, feedback: "The pieces are still joined at the bottom, that root is chunky, push the cleaver down until it meets the wood."}
  - {task: vegetable_cutting, variation: jar_beside, pattern: multi_clause, feedback: "Keep the blade away from that little jar and do both cuts nearer the tip of the carrot."}
  - {task: vegetable_cutting, pattern: language, refuse: it, feedback: "Taglia delle fette più sottili, per favore."}
  - {task: stir_fry, pattern: held_object, feedback: "Hold the pan a little higher while you stir.", objective: {coordination: asym_l, terms: [{kind: offset, point: left, direction: up, distance: 0.05, when: all, weight: 2.0}]}}
  - {task: stir_fry, pattern: held_object, feedback: "Move the pan a bit to the left and keep stirring.", objective: {coordination: asym_l, terms: [{kind: offset, point: left, direction: left, distance: 0.05, when: all, weight: 2.0}]}}
  - {task: stir_fry, pattern: held_object, feedback: "Push the pan a bit further away from me while you stir.", objective: {coordination: asym_l, terms: [{kind: offset, point: left, direction: forward, distance: 0.05, when: all, weight: 2.0}]}}
  - {task: stir_fry, variation: near_side, pattern: deixis, feedback: "Only work the food on my side of the pan."}
  - {task: stir_fry, pattern: deixis, feedback: "Stir only over on the far side, away from me.", objective: {coordination: uni_r, terms: [{kind: stay_in_region, point: spatula.tip, region: pan.surface.far, when: all, weight: 8.0}, {kind: coverage, point: spatula.tip, region: pan.surface.far, radius: 0.03, height: 0.015, weight: 0.5}]}}
  - {task: stir_fry, variation: left_side, pattern: deixis, feedback: "Alright, stick to the left bit of the pan now."}
  - {task: stir_fry, variation: small_pan, pattern: negation, feedback: "You're spilling over the edge, never leave the inside of this little pan."}
  - {task: stir_fry, variation: egg_left, pattern: negation, feedback: "Keep the spatula off the egg, stir anywhere but the left side."}
  - {task: stir_fry, variation: right_side, pattern: negation, feedback: "Instead of the left, do your stirring over on the right."}
  - {task: stir_fry, variation: more_food, pattern: amount, amount: 0.025, feedback: "Raise the spatula about two and a half centimetres, there's a lot more food in there now."}
  - {task: stir_fry, pattern: amount, amount: 0.04, feedback: "Hold the pan 4 cm lower while you stir.", objective: {coordination: asym_l, terms: [{kind: offset, point: left, direction: down, distance: 0.04, when: all, weight: 2.0}]}}
  - {task: stir_fry, pattern: amount, amount: 0.0254, feedback: "Move your stirring one inch to the right.", objective: {coordination: uni_r, terms: [{kind: offset, point: spatula.tip, direction: right, distance: 0.0254, when: all, weight: 2.0}]}}
  - {task: stir_fry, variation: big_pan, pattern: vocabulary, feedback: "It's a huge wok, sweep the turner out to the sides as well as round the middle."}
  - {task: stir_fry, variation: lid_far, pattern: vocabulary, feedback: "The cover is propped over the back of the skillet, so stay at the front with your spoon."}
  - {task: stir_fry, variation: tongs_right, pattern: multi_clause, feedback: "Keep to the left half of the pan and stay clear of the tongs."}
  - {task: stir_fry, pattern: language, refuse: pl, feedback: "Mieszaj tylko po lewej stronie patelni, proszę."}
  - {task: steak_flip, pattern: held_object, feedback: "Hold the pan a bit higher when you do the flip.", objective: {coordination: asym_l, terms: [{kind: offset, point: left, direction: up, distance: 0.05, when: all, weight: 2.0}]}}
  - {task: steak_flip, pattern: held_object, feedback: "Bring the pan a little closer to me and flip it there.", objective: {coordination: asym_l, terms: [{kind: offset, point: left, direction: backward, distance: 0.05, when: all, weight: 2.0}]}}
  - {task: steak_flip, pattern: held_object, feedback: "Shift the pan over to the left a bit, then flip.", objective: {coordination: asym_l, terms: [{kind: offset, point: left, direction: left, distance: 0.05, when: all, weight: 2.0}]}}
  - {task: steak_flip, variation: near_side, pattern: deixis, feedback: "I want it on my side of the pan once it's turned."}
  - {task: steak_flip, variation: left_side, pattern: deixis, feedback: "Turn it over onto the half on my left."}
  - {task: steak_flip, variation: keep_low, pattern: deixis, feedback: "All right, but keep the spatula close to the pan this time, only a small lift."}
  - {task: steak_flip, variation: small_pan, pattern: negation, feedback: "It ends up half on the lip, this pan is small, don't fling it so far forward."}
  - {task: steak_flip, variation: right_side, pattern: negation, feedback: "Not on the left, put it on the right half this time."}
  - {task: steak_flip, variation: hood_above, pattern: negation, feedback: "After you turn it, don't swing the spatula up, there's a hood hanging low overhead."}
  - {task: steak_flip, variation: near_side, pattern: amount, amount: 0.06, feedback: "Do the flip from six centimetres closer to me."}
  - {task: steak_flip, variation: left_side, pattern: amount, amount: 0.045, feedback: "Move the whole flip 45 mm to the left."}
  - {task: steak_flip, variation: big_steak, pattern: amount, amount: 0.038, feedback: "It's a long steak, start the flip about an inch and a half nearer to me."}
  - {task: steak_flip, variation: thick_steak, pattern: vocabulary, feedback: "That's a chunky slab of meat, give the flipper more height before you roll it over."}
  - {task: steak_flip, variation: sauce_spot, pattern: vocabulary, feedback: "Keep the meat out of that puddle of gravy, land it over to the left."}
  - {task: steak_flip, variation: shaker_in_pan, pattern: multi_clause, feedback: "Start the flip further back and keep the spatula away from the salt shaker."}
  - {task: steak_flip, pattern: language, refuse: tr, feedback: "Bifteği tavanın sol tarafına çevir, lütfen."}
