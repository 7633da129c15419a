# Held-out phrasings, round 6 (issue 14): written blind, by a helper that never saw the offline reasoner,
# its word lists, prompts or earlier rounds, from the tasks' variation files and the Objective schema only.
# Each item is how a person standing behind the robot might say it; the answer is the named variation's
# annotated objective, or the objective given here (unstated distances are 0.05 m). Left = +y, forward =
# +x (away from the person), so "toward me" is backward.
version: 1
items:
  # ---------------------------------------------------------------- bowl_shelve (sym)
  - {task: bowl_shelve, variation: carry_higher, pattern: held_object, feedback: "Hold the bowl up higher while you're bringing it over, it's skimming the table."}
  - {task: bowl_shelve, variation: vase_in_path, pattern: held_object, feedback: "the bowl has to go up and over that vase, not through it"}
  - {task: bowl_shelve, variation: short_bowl, pattern: held_object, feedback: "You're letting go of the bowl too early. Bring it down till it's actually sitting on the board."}
  - {task: bowl_shelve, variation: cup_on_shelf, pattern: deixis, feedback: "leave the bowl nearer my side of the shelf, the cup's taking up the back"}
  - {task: bowl_shelve, variation: left_side, pattern: deixis, feedback: "Could it go over on my left, at that end of the shelf?"}
  - {task: bowl_shelve, pattern: deixis, feedback: "hmm, it's sticking out. slide it a little further from me on the board", objective: {coordination: sym, terms: [{kind: offset, point: bowl.center, direction: forward, distance: 0.05}]}}
  - {task: bowl_shelve, variation: top_shelf, pattern: negation, feedback: "Don't put it on the lower board, that bowl lives on the upper one."}
  - {task: bowl_shelve, variation: lamp_above, pattern: negation, feedback: "never raise it that high with the light hanging there, stay underneath it"}
  - {task: bowl_shelve, variation: right_side, pattern: negation, feedback: "Not in the middle — over on the right end of the shelf, please."}
  - {task: bowl_shelve, pattern: amount, amount: 0.0508, feedback: "ok so shift it a couple of inches left when you set it down", objective: {coordination: sym, terms: [{kind: offset, point: bowl.center, direction: left, distance: 0.0508}]}}
  - {task: bowl_shelve, pattern: amount, amount: 0.03, feedback: "Put it three centimetres deeper into the shelf.", objective: {coordination: sym, terms: [{kind: offset, point: bowl.center, direction: forward, distance: 0.03}]}}
  - {task: bowl_shelve, pattern: amount, amount: 0.015, feedback: "bring it 15 mm toward me, that's all", objective: {coordination: sym, terms: [{kind: offset, point: bowl.center, direction: backward, distance: 0.015}]}}
  - {task: bowl_shelve, variation: top_shelf, pattern: vocabulary, feedback: "Stick it on the highest board of the rack, would you?"}
  - {task: bowl_shelve, variation: ladle_in_bowl, pattern: vocabulary, feedback: "The ladle's poking up out of it, so it has to go on the top rack where there's headroom."}
  - {task: bowl_shelve, variation: vase_in_path, pattern: multi_clause, feedback: "Lift it over the vase and then set it on the bottom shelf like before."}
  - {task: bowl_shelve, pattern: language, refuse: fr, feedback: "Mets le bol sur l'étagère du haut, s'il te plaît."}
  # ---------------------------------------------------------------- pot_place (sym)
  - {task: pot_place, variation: carry_higher, pattern: held_object, feedback: "Carry the pot higher over the counter — lift it well up on the way."}
  - {task: pot_place, pattern: held_object, feedback: "could you slide the pot a little to the left when you set it down", objective: {coordination: sym, terms: [{kind: offset, point: pot.center, direction: left, distance: 0.05}]}}
  - {task: pot_place, variation: kettle_in_path, pattern: held_object, feedback: "bring the pot up over the kettle instead of knocking into it"}
  - {task: pot_place, variation: back_of_burner, pattern: deixis, feedback: "Push it further away from me on the burner."}
  - {task: pot_place, variation: right_burner, pattern: deixis, feedback: "use the burner on my right this time"}
  - {task: pot_place, pattern: deixis, feedback: "Set it down a little closer to where I'm standing, please.", objective: {coordination: sym, terms: [{kind: offset, point: pot.center, direction: backward, distance: 0.05}]}}
  - {task: pot_place, variation: full_pot, pattern: negation, feedback: "don't swing it up high, it's full to the brim"}
  - {task: pot_place, variation: range_hood, pattern: negation, feedback: "Don't bring the pot up so high near the front, that hood's right there."}
  - {task: pot_place, variation: right_burner, pattern: negation, feedback: "anything but the left ring. go to the other one"}
  - {task: pot_place, variation: back_of_burner, pattern: amount, amount: 0.04, feedback: "It should sit about four centimetres further back on the burner."}
  - {task: pot_place, pattern: amount, amount: 0.0381, feedback: "can you nudge the pot an inch and a half to the left on the burner?", objective: {coordination: sym, terms: [{kind: offset, point: pot.center, direction: left, distance: 0.0381}]}}
  - {task: pot_place, pattern: amount, amount: 0.02, feedback: "Move it toward me by two centimetres or so.", objective: {coordination: sym, terms: [{kind: offset, point: pot.center, direction: backward, distance: 0.02}]}}
  - {task: pot_place, variation: tall_pot, pattern: vocabulary, feedback: "that's the big stockpot, it's deeper — stop before the bottom hits the hob"}
  - {task: pot_place, variation: short_pot, pattern: vocabulary, feedback: "It's just a little saucepan. Lower it all the way onto the ring instead of dropping it."}
  - {task: pot_place, variation: pan_on_burner, pattern: multi_clause, feedback: "keep clear of the frying pan and put the pot down on the right-hand burner"}
  - {task: pot_place, pattern: language, refuse: de, feedback: "Stell den Topf bitte auf die rechte Herdplatte."}
  # ---------------------------------------------------------------- plate_wiping (the wiping arm: uni_r)
  - {task: plate_wiping, pattern: held_object, feedback: "Hold the plate a bit closer to me while you wipe it.", objective: {coordination: asym_l, terms: [{kind: offset, point: plate.center, direction: backward, distance: 0.05}]}}
  - {task: plate_wiping, pattern: held_object, feedback: "lift the plate up a little, it's too low", objective: {coordination: asym_l, terms: [{kind: offset, point: plate.center, direction: up, distance: 0.05}]}}
  - {task: plate_wiping, pattern: held_object, feedback: "Can you move the plate over to the left some?", objective: {coordination: asym_l, terms: [{kind: offset, point: plate.center, direction: left, distance: 0.05}]}}
  - {task: plate_wiping, variation: faucet_above, pattern: deixis, feedback: "just wipe the half nearest me, the tap's over the other end"}
  - {task: plate_wiping, variation: far_half, pattern: deixis, feedback: "Only do the side of the plate that's away from me this time."}
  - {task: plate_wiping, variation: left_half, pattern: deixis, feedback: "just the bit on my left, thanks"}
  - {task: plate_wiping, variation: cup_on_plate, pattern: negation, feedback: "Leave the cup be and don't wipe where it's standing, do the other half."}
  - {task: plate_wiping, variation: knife_on_plate, pattern: negation, feedback: "don't touch the knife on the right, clean the other side instead"}
  - {task: plate_wiping, variation: small_plate, pattern: negation, feedback: "You're not staying on the plate — keep that sponge inside the rim, it's only a saucer."}
  - {task: plate_wiping, pattern: amount, amount: 0.03, feedback: "bring the plate three centimetres toward me", objective: {coordination: asym_l, terms: [{kind: offset, point: plate.center, direction: backward, distance: 0.03}]}}
  - {task: plate_wiping, pattern: amount, amount: 0.0254, feedback: "Raise the plate about an inch, please.", objective: {coordination: asym_l, terms: [{kind: offset, point: plate.center, direction: up, distance: 0.0254}]}}
  - {task: plate_wiping, pattern: amount, amount: 0.02, feedback: "your strokes are a bit off, shift them about 2 cm to the right", objective: {coordination: uni_r, terms: [{kind: offset, point: sponge.bottom, direction: right, distance: 0.02, when: all}]}}
  - {task: plate_wiping, variation: big_plate, pattern: vocabulary, feedback: "It's one of the big dinner plates, so reach right out to the rim, not just the middle."}
  - {task: plate_wiping, variation: long_platter, pattern: vocabulary, feedback: "this is the long fish dish, scrub it from one end to the other"}
  - {task: plate_wiping, pattern: multi_clause, feedback: "Bring the plate toward me and only wipe the left half of it.", objective: {coordination: uncoord_bi, terms: [{kind: offset, point: plate.center, direction: backward, distance: 0.05}, {kind: stay_in_region, point: sponge.bottom, region: plate.surface.left, when: all, weight: 2.0}, {kind: coverage, point: sponge.bottom, region: plate.surface.left, radius: 0.03, height: 0.015, weight: 2.0}]}}
  - {task: plate_wiping, pattern: language, refuse: es, feedback: "Limpia solo la mitad izquierda del plato, por favor."}
  # ---------------------------------------------------------------- vegetable_cutting (the cutting arm: uni_r)
  - {task: vegetable_cutting, pattern: held_object, feedback: "Can you slide the carrot toward the back of the board a little?", objective: {coordination: asym_l, terms: [{kind: offset, point: left, direction: forward, distance: 0.05}]}}
  - {task: vegetable_cutting, pattern: held_object, feedback: "shift the carrot over to the left a bit before you cut", objective: {coordination: asym_l, terms: [{kind: offset, point: left, direction: left, distance: 0.05}]}}
  - {task: vegetable_cutting, pattern: held_object, feedback: "Scoot the carrot a little to the right.", objective: {coordination: asym_l, terms: [{kind: offset, point: left, direction: right, distance: 0.05}]}}
  - {task: vegetable_cutting, variation: near_tip, pattern: deixis, feedback: "take the slices from the far end, away from your hand"}
  - {task: vegetable_cutting, pattern: deixis, feedback: "Bring the carrot over here, closer to where I'm standing.", objective: {coordination: asym_l, terms: [{kind: offset, point: left, direction: backward, distance: 0.05}]}}
  - {task: vegetable_cutting, variation: second_carrot, pattern: deixis, feedback: "only cut the one you've got in your hand, not that one over there"}
  - {task: vegetable_cutting, variation: thin_carrot, pattern: negation, feedback: "Don't go through into the board — stop the knife on top of it."}
  - {task: vegetable_cutting, variation: jar_beside, pattern: negation, feedback: "leave the jar alone, keep your cuts away from it, down toward the tip"}
  - {task: vegetable_cutting, variation: thick_slices, pattern: negation, feedback: "Not such thin bits, I want them fatter."}
  - {task: vegetable_cutting, variation: thick_slices, pattern: amount, amount: 0.02, feedback: "make the second slice about two centimetres wider"}
  - {task: vegetable_cutting, pattern: amount, amount: 0.0254, feedback: "Move both cuts an inch toward the tip.", objective: {coordination: uni_r, terms: [{kind: offset, point: knife.edge, direction: right, distance: 0.0254, when: all}]}}
  - {task: vegetable_cutting, pattern: amount, amount: 0.01, feedback: "hmm, could the slices be about a centimetre thinner?", objective: {coordination: uni_r, terms: [{kind: offset, point: knife.edge, direction: left, distance: 0.01}]}}
  - {task: vegetable_cutting, variation: thick_carrot, pattern: vocabulary, feedback: "This one's a fat carrot, get the blade right down to the chopping board."}
  - {task: vegetable_cutting, variation: thin_slices, pattern: vocabulary, feedback: "paper-thin rounds please, like little coins"}
  - {task: vegetable_cutting, variation: peeler_on_board, pattern: multi_clause, feedback: "Avoid the peeler and move both of your cuts further toward the tip."}
  - {task: vegetable_cutting, pattern: language, refuse: it, feedback: "Taglia le fette più sottili, per favore."}
  # ---------------------------------------------------------------- stir_fry (the stirring arm: uni_r)
  - {task: stir_fry, pattern: held_object, feedback: "Hold the pan a bit higher.", objective: {coordination: asym_l, terms: [{kind: offset, point: left, direction: up, distance: 0.05}]}}
  - {task: stir_fry, pattern: held_object, feedback: "bring the pan closer to me while you stir", objective: {coordination: asym_l, terms: [{kind: offset, point: left, direction: backward, distance: 0.05}]}}
  - {task: stir_fry, pattern: held_object, feedback: "Lower the pan a little, you're holding it too high.", objective: {coordination: asym_l, terms: [{kind: offset, point: left, direction: down, distance: 0.05}]}}
  - {task: stir_fry, variation: near_side, pattern: deixis, feedback: "stir on the side nearest me"}
  - {task: stir_fry, pattern: deixis, feedback: "Just the far half of the pan, the part away from me.", objective: {coordination: uni_r, terms: [{kind: stay_in_region, point: spatula.tip, region: pan.surface.far, when: all, weight: 8.0}, {kind: coverage, point: spatula.tip, region: pan.surface.far, radius: 0.03, height: 0.015, weight: 0.5}]}}
  - {task: stir_fry, variation: left_side, pattern: deixis, feedback: "only stir the bit on my left"}
  - {task: stir_fry, variation: egg_left, pattern: negation, feedback: "Don't you dare break that egg, keep the spatula off the left side."}
  - {task: stir_fry, variation: tongs_right, pattern: negation, feedback: "leave the tongs where they are and don't stir over on the right"}
  - {task: stir_fry, variation: right_side, pattern: negation, feedback: "Not the whole pan. Just the right half."}
  - {task: stir_fry, variation: more_food, pattern: amount, amount: 0.0254, feedback: "the food's piled up higher now, ride the spatula about an inch higher"}
  - {task: stir_fry, pattern: amount, amount: 0.03, feedback: "Raise the pan three centimetres.", objective: {coordination: asym_l, terms: [{kind: offset, point: left, direction: up, distance: 0.03}]}}
  - {task: stir_fry, pattern: amount, amount: 0.005, feedback: "keep the spatula 5 mm higher, it's scraping the bottom", objective: {coordination: uni_r, terms: [{kind: offset, point: spatula.tip, direction: up, distance: 0.005, when: all}]}}
  - {task: stir_fry, variation: big_pan, pattern: vocabulary, feedback: "It's the big wok today, so get all the way out to the edges."}
  - {task: stir_fry, variation: small_pan, pattern: vocabulary, feedback: "tiny skillet this time, keep the stirring tight so you don't go over the lip"}
  - {task: stir_fry, variation: lid_far, pattern: multi_clause, feedback: "Stay clear of that lid and just stir the front half."}
  - {task: stir_fry, pattern: language, refuse: pt, feedback: "Mexe só do lado direito da frigideira, por favor."}
  # ---------------------------------------------------------------- steak_flip (the flipping arm: uni_r)
  - {task: steak_flip, pattern: held_object, feedback: "hold the pan nearer to me", objective: {coordination: asym_l, terms: [{kind: offset, point: left, direction: backward, distance: 0.05}]}}
  - {task: steak_flip, pattern: held_object, feedback: "Lift the pan up a touch while you flip.", objective: {coordination: asym_l, terms: [{kind: offset, point: left, direction: up, distance: 0.05}]}}
  - {task: steak_flip, pattern: held_object, feedback: "move the pan over to the right a little", objective: {coordination: asym_l, terms: [{kind: offset, point: left, direction: right, distance: 0.05}]}}
  - {task: steak_flip, variation: near_side, pattern: deixis, feedback: "Flip it so it lands on the half closest to me."}
  - {task: steak_flip, variation: left_side, pattern: deixis, feedback: "I want it over on my left side of the pan"}
  - {task: steak_flip, variation: small_pan, pattern: deixis, feedback: "It's a little pan and the steak keeps landing on the rim over there. Flip from nearer my side."}
  - {task: steak_flip, variation: hood_above, pattern: negation, feedback: "don't swing the spatula up so high, the hood's right above it"}
  - {task: steak_flip, variation: sauce_spot, pattern: negation, feedback: "Don't drop it in the sauce — flip it over on the left instead."}
  - {task: steak_flip, variation: keep_low, pattern: negation, feedback: "no big high flips, the oil's spitting. keep it low"}
  - {task: steak_flip, variation: near_side, pattern: amount, amount: 0.06, feedback: "Land it about six centimetres closer to me."}
  - {task: steak_flip, pattern: amount, amount: 0.0508, feedback: "could you flip it a couple of inches to the left?", objective: {coordination: uni_r, terms: [{kind: offset, point: right, direction: left, distance: 0.0508, when: all}]}}
  - {task: steak_flip, pattern: amount, amount: 0.02, feedback: "Hold the pan two centimetres higher.", objective: {coordination: asym_l, terms: [{kind: offset, point: left, direction: up, distance: 0.02}]}}
  - {task: steak_flip, variation: thick_steak, pattern: vocabulary, feedback: "that's a thick ribeye, give it more lift so it actually turns over"}
  - {task: steak_flip, variation: big_steak, pattern: vocabulary, feedback: "That's a long T-bone, it keeps ending up by the far rim. Start the flip nearer this side."}
  - {task: steak_flip, variation: shaker_in_pan, pattern: multi_clause, feedback: "mind the salt shaker and flip from a bit further toward me so it lands clear of it"}
  - {task: steak_flip, pattern: language, refuse: nl, feedback: "Draai de biefstuk om aan de linkerkant van de pan, alsjeblieft."}
