# Held-out phrasings, round 8 (issue 14): written blind, by a helper that never saw the offline reasoner,
# its word lists, prompts or earlier rounds, from the tasks' variation files and the Objective schema only.
# Conventions: left = +y, forward = +x = away from the person; the person stands behind the robot at -x,
# facing the same way, so "toward me", "closer to me", "my side" and "the near half" are backward (-x),
# "away from me" and "the back of the burner" are forward (+x), and the robot's left is the person's left.
# Unstated distances are 0.05 m. "right" that is not a side ("all right", "right, okay", "right down",
# "right over") is not a direction. In the asymmetric tasks the left hand holds the plate / carrot / pan:
# moving the held object (the tool following) is asym_l with an offset of plate.center (plate_wiping) or
# of the left end effector (carrot, pans: they have no held point of their own), when: all (the same work
# done in another place); a change of only the tool's motion is uni_r. Amounts are in metres (1 inch =
# 0.0254 m). Explicit objectives are scored in the task's nominal scene, so they name no variation obstacle.
version: 1
items:
  # ---------------------------------------------------------------- bowl_shelve
  - {task: bowl_shelve, variation: tall_bowl, pattern: held_object, feedback: "uh, heads up, this bowl's a lot deeper than the usual one, so the bottom's going to hit the board before your hands get down. stop a bit sooner"}
  - {task: bowl_shelve, variation: short_bowl, pattern: held_object, feedback: "that's only a little shallow dish and you keep letting go of it way up in the air. take it right down until it's sitting on the wood"}
  - {task: bowl_shelve, variation: ladle_in_bowl, pattern: held_object, feedback: "the serving spoon sticking up out of the bowl won't clear the board above it, so it'll have to go up on the highest shelf"}
  - {task: bowl_shelve, variation: cup_on_shelf, pattern: deixis, feedback: "there's a mug at the very back of that shelf, so leave the bowl on my side of it, nearer the edge"}
  - {task: bowl_shelve, variation: top_shelf, pattern: deixis, feedback: "all right, change of plan, top shelf for this one"}
  - {task: bowl_shelve, variation: left_side, pattern: deixis, feedback: "put it down on the bottom shelf but over toward your left hand, at that end"}
  - {task: bowl_shelve, variation: top_shelf, pattern: negation, feedback: "no no, I never keep bowls down low, they live on the upper board"}
  - {task: bowl_shelve, variation: right_side, pattern: negation, feedback: "not in the middle and not on the left, over at the right-hand end of the shelf please"}
  - {task: bowl_shelve, variation: lamp_above, pattern: negation, feedback: "don't swing it up so high on the way over, that pendant light is hanging just above the path"}
  - {task: bowl_shelve, variation: left_side, pattern: amount, amount: 0.1, feedback: "could you set it about ten centimetres further left on the bottom shelf?"}
  - {task: bowl_shelve, variation: cup_on_shelf, pattern: amount, amount: 0.038, feedback: "the cup's taking up the back, so stop an inch and a half short of where you'd normally put it"}
  - {task: bowl_shelve, pattern: amount, amount: 0.03, feedback: "just nudge it three centimetres to the right when you put it down", objective: {coordination: sym, terms: [{kind: offset, point: bowl.center, direction: right, distance: 0.03, weight: 2.0}, {kind: reach, point: bowl.center, target: shelf.lower.space, when: end}]}}
  - {task: bowl_shelve, variation: top_shelf, pattern: vocabulary, feedback: "pop the dish up on the high rack, would you"}
  - {task: bowl_shelve, variation: vase_in_path, pattern: vocabulary, feedback: "there's a jug of flowers standing between you and the cupboard, lift the dish up over it"}
  - {task: bowl_shelve, pattern: multi_clause, feedback: "lift it up higher while you carry it over, and then set it down at the left end of the bottom shelf", objective: {coordination: sym, terms: [{kind: pass_above, point: bowl.center, height: 0.27, weight: 2.0}, {kind: reach, point: bowl.center, target: shelf.lower.left, when: end, weight: 2.0}, {kind: offset, point: bowl.center, direction: left, distance: 0.1}]}}
  - {task: bowl_shelve, pattern: language, refuse: pt, feedback: "Põe a tigela na prateleira de cima, por favor."}
  # ---------------------------------------------------------------- pot_place
  - {task: pot_place, variation: tall_pot, pattern: held_object, feedback: "careful, that's the tall soup pot, its bottom hangs way lower than the usual one, you'll bash it into the burner"}
  - {task: pot_place, variation: short_pot, pattern: held_object, feedback: "it's just a little milk pan, and you're letting go while it's still floating above the burner. take it all the way down first"}
  - {task: pot_place, variation: full_pot, pattern: held_object, feedback: "um, it's full right to the top with broth, so please no big lift, keep it down low and steady as you bring it over"}
  - {task: pot_place, variation: back_of_burner, pattern: deixis, feedback: "could you put it deeper on that burner, further away from where I'm standing?"}
  - {task: pot_place, pattern: deixis, feedback: "bring it a little closer to me on the burner, it's too far in", objective: {coordination: sym, terms: [{kind: offset, point: pot.center, direction: backward, distance: 0.05, weight: 2.0}, {kind: reach, point: pot.center, target: burner.left.space, when: end}]}}
  - {task: pot_place, variation: carry_higher, pattern: deixis, feedback: "right, okay, same burner as always, but give it more lift on the way over"}
  - {task: pot_place, variation: pan_on_burner, pattern: negation, feedback: "not that one, there's already a frying pan sitting on it. the free burner, please"}
  - {task: pot_place, variation: right_burner, pattern: negation, feedback: "hmm, no, not the left ring. I want it on the right-hand one instead"}
  - {task: pot_place, variation: range_hood, pattern: negation, feedback: "whoa, not so high, the cooker hood is hanging just above, stay beneath it"}
  - {task: pot_place, variation: back_of_burner, pattern: amount, amount: 0.04, feedback: "push it back about four centimetres on that burner"}
  - {task: pot_place, pattern: amount, amount: 0.02, feedback: "scoot it over twenty millimetres to the left", objective: {coordination: sym, terms: [{kind: offset, point: pot.center, direction: left, distance: 0.02, weight: 2.0}, {kind: reach, point: pot.center, target: burner.left.space, when: end}]}}
  - {task: pot_place, pattern: amount, amount: 0.0254, feedback: "same burner, just an inch more to the right", objective: {coordination: sym, terms: [{kind: offset, point: pot.center, direction: right, distance: 0.0254, weight: 2.0}, {kind: reach, point: pot.center, target: burner.left.space, when: end}]}}
  - {task: pot_place, variation: right_burner, pattern: vocabulary, feedback: "stick the pot on the right hob, would you"}
  - {task: pot_place, variation: kettle_in_path, pattern: vocabulary, feedback: "there's a tall green jug between you and the cooker, go up and over it with the saucepan"}
  - {task: pot_place, pattern: multi_clause, feedback: "keep it low and steady the whole way, and put it on the right-hand burner this time", objective: {coordination: sym, terms: [{kind: stay_in_region, point: pot.center, region: low_band, when: all, weight: 2.0}, {kind: reach, point: pot.center, target: burner.right.space, when: end, weight: 2.0}, {kind: reach, point: pot.bottom, target: burner.right, when: end, tolerance: 0.02}]}}
  - {task: pot_place, pattern: language, refuse: nl, feedback: "Zet de pan op de rechterpit, alsjeblieft."}
  # ---------------------------------------------------------------- plate_wiping
  - {task: plate_wiping, pattern: held_object, feedback: "can you hold the plate a bit more over to the left while you clean it?", objective: {coordination: asym_l, terms: [{kind: offset, point: plate.center, direction: left, distance: 0.05, when: all, weight: 2.0}]}}
  - {task: plate_wiping, pattern: held_object, feedback: "lift the plate up a little for me while you scrub it", objective: {coordination: asym_l, terms: [{kind: offset, point: plate.center, direction: up, distance: 0.05, when: all, weight: 2.0}]}}
  - {task: plate_wiping, variation: big_plate, pattern: held_object, feedback: "that's a huge serving plate, you're only doing the middle, get right out to the rim"}
  - {task: plate_wiping, variation: far_half, pattern: deixis, feedback: "only the back bit please, the part furthest from where I'm standing"}
  - {task: plate_wiping, pattern: deixis, feedback: "just do my side of the plate, the half nearest me", objective: {coordination: uni_r, terms: [{kind: stay_in_region, point: sponge.bottom, region: plate.surface.near, when: all, weight: 2.0}, {kind: coverage, point: sponge.bottom, region: plate.surface.near, radius: 0.03, height: 0.015, weight: 2.0}]}}
  - {task: plate_wiping, variation: left_half, pattern: deixis, feedback: "okay, right, now just the left-hand half"}
  - {task: plate_wiping, variation: knife_on_plate, pattern: negation, feedback: "there's a knife lying across the right of the plate, don't go near it, wipe anywhere but there"}
  - {task: plate_wiping, variation: small_plate, pattern: negation, feedback: "stop going off the sides, you're scrubbing thin air. this one's tiny, never leave the plate"}
  - {task: plate_wiping, variation: right_half, pattern: negation, feedback: "not the left half, I already did that bit. do the other half"}
  - {task: plate_wiping, pattern: amount, amount: 0.02, feedback: "hold the plate two centimetres lower, it's too high up", objective: {coordination: asym_l, terms: [{kind: offset, point: plate.center, direction: down, distance: 0.02, when: all, weight: 2.0}]}}
  - {task: plate_wiping, pattern: amount, amount: 0.015, feedback: "shift your strokes over about fifteen millimetres to the left", objective: {coordination: uni_r, terms: [{kind: offset, point: sponge.bottom, direction: left, distance: 0.015, when: all, weight: 2.0}, {kind: coverage, point: sponge.bottom, region: plate.surface, radius: 0.03, height: 0.015}]}}
  - {task: plate_wiping, pattern: amount, amount: 0.0254, feedback: "bring the plate in toward me by an inch or so, then carry on wiping", objective: {coordination: asym_l, terms: [{kind: offset, point: plate.center, direction: backward, distance: 0.0254, when: all, weight: 2.0}]}}
  - {task: plate_wiping, variation: faucet_above, pattern: vocabulary, feedback: "the mixer spout's hanging over the far rim, so just scrub the bit nearest me"}
  - {task: plate_wiping, variation: cup_on_plate, pattern: vocabulary, feedback: "there's a mug sitting on the plate's left side, so only sponge down the right half"}
  - {task: plate_wiping, pattern: multi_clause, feedback: "wipe the right half, and once you're done there give the back half a go as well", objective: {coordination: uni_r, terms: [{kind: coverage, point: sponge.bottom, region: plate.surface.right, radius: 0.03, height: 0.015, weight: 2.0}, {kind: coverage, point: sponge.bottom, region: plate.surface.far, radius: 0.03, height: 0.015, weight: 2.0}]}}
  - {task: plate_wiping, pattern: language, refuse: sv, feedback: "Torka bara vänstra halvan av tallriken, tack."}
  # ---------------------------------------------------------------- vegetable_cutting
  - {task: vegetable_cutting, variation: thick_carrot, pattern: held_object, feedback: "this carrot's a real fat one and your knife's stopping halfway, go right down through it"}
  - {task: vegetable_cutting, variation: short_carrot, pattern: held_object, feedback: "it's a stubby little carrot, your second slice is dropping off the end. keep both of them on it"}
  - {task: vegetable_cutting, pattern: held_object, feedback: "hold the carrot a bit further away from me and do the cutting there", objective: {coordination: asym_l, terms: [{kind: offset, point: left, direction: forward, distance: 0.05, when: all, weight: 2.0}]}}
  - {task: vegetable_cutting, variation: near_tip, pattern: deixis, feedback: "slice at the other end, the bit furthest from the hand you're holding it with"}
  - {task: vegetable_cutting, pattern: deixis, feedback: "slide the carrot toward me a little before you chop", objective: {coordination: asym_l, terms: [{kind: offset, point: left, direction: backward, distance: 0.05, when: all, weight: 2.0}]}}
  - {task: vegetable_cutting, variation: thin_slices, pattern: deixis, feedback: "right, good, now make the slices a bit thinner"}
  - {task: vegetable_cutting, variation: thin_carrot, pattern: negation, feedback: "whoa, you're gouging the chopping board, don't push that far down"}
  - {task: vegetable_cutting, variation: thick_slices, pattern: negation, feedback: "no, not such thin little slivers, chunkier than that"}
  - {task: vegetable_cutting, variation: second_carrot, pattern: negation, feedback: "leave the spare carrot beside it alone, the blade mustn't ever touch that one"}
  - {task: vegetable_cutting, variation: thick_slices, pattern: amount, amount: 0.02, feedback: "cut them about two centimetres thicker than that"}
  - {task: vegetable_cutting, variation: near_tip, pattern: amount, amount: 0.0254, feedback: "do your slices roughly an inch further down toward the tip"}
  - {task: vegetable_cutting, pattern: amount, amount: 0.015, feedback: "shift both cuts fifteen millimetres over toward the hand that's holding it", objective: {coordination: uni_r, terms: [{kind: offset, point: knife.edge, direction: left, distance: 0.015, when: all, weight: 2.0}, {kind: reach, point: knife.edge, target: board.top, when: any, tolerance: 0.006}]}}
  - {task: vegetable_cutting, variation: jar_beside, pattern: vocabulary, feedback: "mind the little pepper pot by the carrot, slice a bit further along toward the skinny end"}
  - {task: vegetable_cutting, variation: peeler_on_board, pattern: vocabulary, feedback: "there's a veggie scraper lying on the chopping block where your first chop goes, do them nearer the point"}
  - {task: vegetable_cutting, pattern: multi_clause, feedback: "make the slices chunkier, and try not to scratch the board while you're at it", objective: {coordination: uni_r, terms: [{kind: offset, point: knife.edge, direction: right, distance: 0.02, weight: 2.0}, {kind: reach, point: knife.edge, target: board.top, when: any, tolerance: 0.006}, {kind: keep_away, point: knife.edge, obstacle: board, margin: 0.002}]}}
  - {task: vegetable_cutting, pattern: language, refuse: ru, feedback: "Нарежь морковку потоньше, пожалуйста."}
  # ---------------------------------------------------------------- stir_fry
  - {task: stir_fry, variation: big_pan, pattern: held_object, feedback: "this wok's massive and you're only stirring the middle, sweep around the outside too"}
  - {task: stir_fry, variation: more_food, pattern: held_object, feedback: "the pan's piled a lot higher now, you're shoving the spatula into the food. skim across the top instead"}
  - {task: stir_fry, pattern: held_object, feedback: "drop the pan down a little while you stir, you're holding it too high", objective: {coordination: asym_l, terms: [{kind: offset, point: left, direction: down, distance: 0.05, when: all, weight: 2.0}]}}
  - {task: stir_fry, variation: near_side, pattern: deixis, feedback: "stick to the half of the pan that's on my side"}
  - {task: stir_fry, pattern: deixis, feedback: "pull the pan in toward me a bit and keep stirring", objective: {coordination: asym_l, terms: [{kind: offset, point: left, direction: backward, distance: 0.05, when: all, weight: 2.0}]}}
  - {task: stir_fry, variation: left_side, pattern: deixis, feedback: "right then, just the left part of the pan this time"}
  - {task: stir_fry, variation: small_pan, pattern: negation, feedback: "you're slopping it over the edge, never go past the sides of this little pan"}
  - {task: stir_fry, variation: egg_left, pattern: negation, feedback: "careful, the fried egg's over on the left, stir anywhere except where it is"}
  - {task: stir_fry, variation: right_side, pattern: negation, feedback: "not over there on the left, I meant the right half instead"}
  - {task: stir_fry, variation: more_food, pattern: amount, amount: 0.0254, feedback: "there's more in the pan now, raise the spatula about an inch"}
  - {task: stir_fry, pattern: amount, amount: 0.03, feedback: "move your stirring three centimetres to the left", objective: {coordination: uni_r, terms: [{kind: offset, point: spatula.tip, direction: left, distance: 0.03, when: all, weight: 2.0}, {kind: coverage, point: spatula.tip, region: pan.surface, radius: 0.03, height: 0.015}]}}
  - {task: stir_fry, pattern: amount, amount: 0.019, feedback: "lift the pan maybe three quarters of an inch while you stir", objective: {coordination: asym_l, terms: [{kind: offset, point: left, direction: up, distance: 0.019, when: all, weight: 2.0}]}}
  - {task: stir_fry, variation: lid_far, pattern: vocabulary, feedback: "the cover's propped up on the back edge, keep the turner on the half near me"}
  - {task: stir_fry, variation: tongs_right, pattern: vocabulary, feedback: "there's a metal grabber lying across the right of the skillet, do your mixing on the other half"}
  - {task: stir_fry, pattern: multi_clause, feedback: "make your circles wider so you get the whole pan, but don't let the spatula go over the rim", objective: {coordination: uni_r, terms: [{kind: coverage, point: spatula.tip, region: pan.surface, radius: 0.03, height: 0.015, weight: 3.0}, {kind: stay_in_region, point: spatula.tip, region: pan.surface, when: all, weight: 2.0}]}}
  - {task: stir_fry, pattern: language, refuse: ja, feedback: "フライパンの右側だけを混ぜてください。"}
  # ---------------------------------------------------------------- steak_flip
  - {task: steak_flip, variation: thick_steak, pattern: held_object, feedback: "it's a proper thick slab of meat, take the spatula up higher so it's got room to turn over"}
  - {task: steak_flip, variation: big_steak, pattern: held_object, feedback: "that's a long piece of beef, it keeps ending up against the far edge. pull the flip in a bit toward me"}
  - {task: steak_flip, pattern: held_object, feedback: "raise the pan up a bit while you flip, I can barely see it", objective: {coordination: asym_l, terms: [{kind: offset, point: left, direction: up, distance: 0.05, when: all, weight: 2.0}]}}
  - {task: steak_flip, variation: near_side, pattern: deixis, feedback: "turn it over onto my half of the pan"}
  - {task: steak_flip, variation: keep_low, pattern: deixis, feedback: "all right, less height this time, the oil's spitting all over"}
  - {task: steak_flip, variation: shaker_in_pan, pattern: deixis, feedback: "the salt cellar's sitting at the back of the pan, so bring the steak down nearer to where I am"}
  - {task: steak_flip, variation: keep_low, pattern: negation, feedback: "never swing the turner way up like that, a little flip does it"}
  - {task: steak_flip, variation: sauce_spot, pattern: negation, feedback: "no, keep it out of that pool of gravy in the middle, drop it over on the left"}
  - {task: steak_flip, variation: right_side, pattern: negation, feedback: "not on the left, the right-hand half, please"}
  - {task: steak_flip, variation: near_side, pattern: amount, amount: 0.06, feedback: "land it about six centimetres closer to me"}
  - {task: steak_flip, variation: left_side, pattern: amount, amount: 0.0508, feedback: "shift the flip roughly two inches to the left"}
  - {task: steak_flip, variation: small_pan, pattern: amount, amount: 0.03, feedback: "it's a small pan, bring the flip back three centimetres toward me so it lands in the middle"}
  - {task: steak_flip, variation: hood_above, pattern: vocabulary, feedback: "there's a vent hanging right over the skillet, keep the turner down below it"}
  - {task: steak_flip, variation: left_side, pattern: vocabulary, feedback: "turn the meat over onto the left bit of the frying pan"}
  - {task: steak_flip, pattern: multi_clause, feedback: "flip it onto the right half, and don't raise the spatula so high this time", objective: {coordination: uni_r, terms: [{kind: stay_in_region, point: spatula.center, region: pan.low, when: all, weight: 2.0}, {kind: offset, point: right, direction: right, distance: 0.045, when: all, weight: 2.0}]}}
  - {task: steak_flip, pattern: language, refuse: zh-cn, feedback: "请把牛排翻到锅的左边。"}
