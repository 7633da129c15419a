# Held-out phrasings, round 4: how people who never saw the lexicon talk to the robot. Written blind,
# before any rule that serves them (its writer read neither the offline reasoner nor its lexicon), and
# never used to tune the offline reasoner; a later round of tuning needs a new file. Other people and
# other wording than rounds 2 and 3 (heldout_people.yaml, heldout_people_r3.yaml).
#
# Each item: task; variation (the scene, nominal when absent, and the annotated objective when no
# `objective` is given); pattern (issue 14's failure patterns: held_object, deixis, negation, amount,
# vocabulary, language; multi_clause for requests of several clauses); feedback; optionally
# `objective` (the annotation, when no variation states it), `amount` (metres: every offset term of the
# annotated direction must move within 30% of it) and `refuse` (a language code: the only right
# answer is a one-line refusal that names that language).
version: 1
items:
  # bowl_shelve: both hands carry the bowl (sym)
  - {task: bowl_shelve, variation: right_side, pattern: held_object, feedback: "carry it across and leave the bowl on the right of the shelf"}
  - {task: bowl_shelve, variation: left_side, pattern: held_object, feedback: "both hands on it still, but the bowl goes a little more to the left please"}
  - {task: bowl_shelve, variation: carry_higher, pattern: held_object, feedback: "hold the bowl higher off the table as you bring it over"}
  - {task: bowl_shelve, variation: top_shelf, pattern: deixis, feedback: "no, on the shelf right above that one"}
  - {task: bowl_shelve, pattern: deixis, feedback: "leave it a little nearer to me on the board, not so deep in",
     objective: {coordination: sym, terms: [{kind: offset, point: bowl.center, direction: backward, distance: 0.05}]}}
  - {task: bowl_shelve, variation: cup_on_shelf, pattern: negation, feedback: "don't shove it into the cup at the back, stop short of it"}
  - {task: bowl_shelve, variation: short_bowl, pattern: negation, feedback: "don't let it fall the last bit, it's a shallow one, take it all the way down"}
  - {task: bowl_shelve, variation: right_side, pattern: negation, feedback: "not in the middle, over on the right"}
  - {task: bowl_shelve, pattern: amount, amount: 0.05, feedback: "about 5cm to the left, if you can",
     objective: {coordination: sym, terms: [{kind: offset, point: bowl.center, direction: left, distance: 0.05}]}}
  - {task: bowl_shelve, pattern: amount, amount: 0.03, feedback: "three centimetres nearer to me when it goes down",
     objective: {coordination: sym, terms: [{kind: offset, point: bowl.center, direction: backward, distance: 0.03}]}}
  - {task: bowl_shelve, pattern: amount, amount: 0.0381, feedback: "put it one and a half inches to the right",
     objective: {coordination: sym, terms: [{kind: offset, point: bowl.center, direction: right, distance: 0.0381}]}}
  - {task: bowl_shelve, variation: top_shelf, pattern: vocabulary, feedback: "on the upper shelf, the higher of the two"}
  - {task: bowl_shelve, variation: vase_in_path, pattern: vocabulary, feedback: "watch the flower vase between you and the shelf, the bowl has to clear it"}
  - {task: bowl_shelve, variation: tall_bowl, pattern: vocabulary, feedback: "careful, this bowl's got a deeper bottom to it, you're ramming it into the board"}
  - {task: bowl_shelve, variation: vase_in_path, pattern: multi_clause, feedback: "go over the vase and set it down on the left side of the shelf",
     objective: {coordination: sym, terms: [{kind: pass_above, point: bowl.bottom, obstacle: vase, margin: 0.03}, {kind: reach, point: bowl.center, target: shelf.lower.left}]}}
  - {task: bowl_shelve, pattern: language, refuse: cs, feedback: "polož misku na horní polici, prosím"}
  # pot_place: both hands carry the pot (sym)
  - {task: pot_place, pattern: held_object, feedback: "slide the pot a bit to the right, same burner though",
     objective: {coordination: sym, terms: [{kind: offset, point: pot.center, direction: right, distance: 0.05}]}}
  - {task: pot_place, variation: right_burner, pattern: held_object, feedback: "carry the pot across to the right-hand ring"}
  - {task: pot_place, variation: carry_higher, pattern: held_object, feedback: "hoist the pot up higher between the counter and the stove"}
  - {task: pot_place, variation: back_of_burner, pattern: deixis, feedback: "on the burner, but toward the far side, away from where I'm standing"}
  - {task: pot_place, variation: right_burner, pattern: deixis, feedback: "all right, that's the wrong burner, it's the one on the right"}
  - {task: pot_place, pattern: deixis, feedback: "it's too far in, bring it a bit closer to me",
     objective: {coordination: sym, terms: [{kind: offset, point: pot.center, direction: backward, distance: 0.05}]}}
  - {task: pot_place, variation: range_hood, pattern: negation, feedback: "keep it beneath the hood, don't go up that high"}
  - {task: pot_place, variation: full_pot, pattern: negation, feedback: "don't hoist it up, the pot is full of stock and it'll slosh everywhere"}
  - {task: pot_place, variation: pan_on_burner, pattern: negation, feedback: "not that burner, there's a skillet on it already"}
  - {task: pot_place, pattern: amount, amount: 0.04, feedback: "nudge it 4 cm away from me on the burner",
     objective: {coordination: sym, terms: [{kind: offset, point: pot.center, direction: forward, distance: 0.04}]}}
  - {task: pot_place, pattern: amount, amount: 0.01, feedback: "put it down 1 cm to the left",
     objective: {coordination: sym, terms: [{kind: offset, point: pot.center, direction: left, distance: 0.01}]}}
  - {task: pot_place, pattern: amount, amount: 0.025, feedback: "okay, two and a half centimetres toward me",
     objective: {coordination: sym, terms: [{kind: offset, point: pot.center, direction: backward, distance: 0.025}]}}
  - {task: pot_place, variation: tall_pot, pattern: vocabulary, feedback: "taller pan than usual, its base touches the hob first, so stop a bit higher"}
  - {task: pot_place, variation: short_pot, pattern: vocabulary, feedback: "this is the little shallow saucepan, you're letting go before it's touching the ring"}
  - {task: pot_place, pattern: multi_clause, feedback: "carry it up higher and put it on the right burner",
     objective: {coordination: sym, terms: [{kind: pass_above, point: pot.center, height: 0.3}, {kind: reach, point: pot.center, target: burner.right.space}]}}
  - {task: pot_place, pattern: language, refuse: hu, feedback: "tedd a fazekat a jobb oldali főzőlapra, kérlek"}
  # plate_wiping: the left holds the plate, the right wipes it
  - {task: plate_wiping, pattern: held_object, feedback: "hold the plate out a little further away from me while you clean it",
     objective: {coordination: asym_l, terms: [{kind: offset, point: plate.center, direction: forward, distance: 0.05}]}}
  - {task: plate_wiping, pattern: held_object, feedback: "shift the plate rightwards a touch as you clean it",
     objective: {coordination: asym_l, terms: [{kind: offset, point: plate.center, direction: right, distance: 0.05}]}}
  - {task: plate_wiping, pattern: held_object, feedback: "could the right hand take the plate, and the left do the wiping?",
     objective: {coordination: asym_r, terms: [{kind: coverage, point: sponge.bottom, region: plate.surface}]}}
  - {task: plate_wiping, variation: far_half, pattern: deixis, feedback: "okay, just the half that's further away from me"}
  - {task: plate_wiping, variation: right_half, pattern: deixis, feedback: "right, so now the right half, nothing else"}
  - {task: plate_wiping, pattern: deixis, feedback: "wipe a little closer to me",
     objective: {coordination: uni_r, terms: [{kind: offset, point: sponge.bottom, direction: backward, distance: 0.05}]}}
  - {task: plate_wiping, variation: left_half, pattern: negation, feedback: "skip the right half"}
  - {task: plate_wiping, pattern: negation, feedback: "never the far half, just the near one",
     objective: {coordination: uni_r, terms: [{kind: stay_in_region, point: sponge.bottom, region: plate.surface.near}, {kind: coverage, point: sponge.bottom, region: plate.surface.near}]}}
  - {task: plate_wiping, variation: faucet_above, pattern: negation, feedback: "don't scrub up by the tap, it's hanging over the back edge"}
  - {task: plate_wiping, pattern: amount, amount: 0.0127, feedback: "move the sponge half an inch toward me",
     objective: {coordination: uni_r, terms: [{kind: offset, point: sponge.bottom, direction: backward, distance: 0.0127}]}}
  - {task: plate_wiping, pattern: amount, amount: 0.04, feedback: "shift your wiping 4 centimetres left",
     objective: {coordination: uni_r, terms: [{kind: offset, point: sponge.bottom, direction: left, distance: 0.04}]}}
  - {task: plate_wiping, pattern: amount, amount: 0.02, feedback: "lower the plate by 2 cm while you wipe",
     objective: {coordination: asym_l, terms: [{kind: offset, point: plate.center, direction: down, distance: 0.02}]}}
  - {task: plate_wiping, variation: big_plate, pattern: vocabulary, feedback: "this is a big round serving plate, you're leaving the outer ring dirty"}
  - {task: plate_wiping, variation: cup_on_plate, pattern: vocabulary, feedback: "there's a teacup sat on the left side of the dish, so only do the right half"}
  - {task: plate_wiping, pattern: multi_clause, feedback: "bring the plate closer to me and wipe only the far half",
     objective: {coordination: uncoord_bi, terms: [{kind: offset, point: plate.center, direction: backward, distance: 0.05}, {kind: stay_in_region, point: sponge.bottom, region: plate.surface.far}, {kind: coverage, point: sponge.bottom, region: plate.surface.far}]}}
  - {task: plate_wiping, pattern: language, refuse: ro, feedback: "șterge doar jumătatea stângă a farfuriei, te rog"}
  # vegetable_cutting: the left holds the carrot, the right cuts
  - {task: vegetable_cutting, pattern: held_object, amount: 0.02, feedback: "push the carrot 2 cm away from me",
     objective: {coordination: asym_l, terms: [{kind: offset, point: left, direction: forward, distance: 0.02}]}}
  - {task: vegetable_cutting, pattern: held_object, feedback: "move the carrot a bit to the left, away from the knife",
     objective: {coordination: asym_l, terms: [{kind: offset, point: left, direction: left, distance: 0.05}]}}
  - {task: vegetable_cutting, pattern: held_object, feedback: "the knife should be in your left hand, with the right one holding the carrot down",
     objective: {coordination: asym_r, terms: [{kind: reach, point: knife.edge, target: board.top, when: any}]}}
  - {task: vegetable_cutting, variation: near_tip, pattern: deixis, feedback: "slice right near the tip, not up by your fingers"}
  - {task: vegetable_cutting, variation: thick_slices, pattern: deixis, feedback: "right you are, now cut them further apart"}
  - {task: vegetable_cutting, variation: thick_carrot, pattern: negation, feedback: "no half-cuts please, it's a fat carrot, go down till you touch the board"}
  - {task: vegetable_cutting, variation: peeler_on_board, pattern: negation, feedback: "keep clear of the peeler, don't chop down onto it"}
  - {task: vegetable_cutting, variation: thin_slices, pattern: negation, feedback: "no, not chunks, proper thin slices"}
  - {task: vegetable_cutting, pattern: amount, amount: 0.008, feedback: "cut about 8 mm thinner",
     objective: {coordination: uni_r, terms: [{kind: offset, point: knife.edge, direction: left, distance: 0.008}]}}
  - {task: vegetable_cutting, pattern: amount, amount: 0.00635, feedback: "move both cuts a quarter of an inch closer to the tip",
     objective: {coordination: uni_r, terms: [{kind: offset, point: knife.edge, direction: right, distance: 0.00635, when: all}]}}
  - {task: vegetable_cutting, pattern: amount, amount: 0.003, feedback: "nudge the knife 3 millimetres over toward your holding hand",
     objective: {coordination: uni_r, terms: [{kind: offset, point: knife.edge, direction: left, distance: 0.003, when: all}]}}
  - {task: vegetable_cutting, variation: short_carrot, pattern: vocabulary, feedback: "this is a shorter carrot, your second cut is landing past its end"}
  - {task: vegetable_cutting, variation: jar_beside, pattern: vocabulary, feedback: "there's a pepper pot on the board next to where your first slice goes, do the slices nearer the tip"}
  - {task: vegetable_cutting, variation: thin_carrot, pattern: vocabulary, feedback: "you're cutting into the board underneath, this carrot's a slender one"}
  - {task: vegetable_cutting, variation: second_carrot, pattern: multi_clause, feedback: "stay off the other carrot and make the slices thinner",
     objective: {coordination: uni_r, terms: [{kind: keep_away, point: knife.edge, obstacle: carrot2, margin: 0.06}, {kind: offset, point: knife.edge, direction: left, distance: 0.013}]}}
  - {task: vegetable_cutting, pattern: language, refuse: zh, feedback: "请把胡萝卜切得薄一点"}
  # stir_fry: the left holds the pan, the right stirs
  - {task: stir_fry, pattern: held_object, feedback: "ease the pan away from me a bit while you stir",
     objective: {coordination: asym_l, terms: [{kind: offset, point: left, direction: forward, distance: 0.05}]}}
  - {task: stir_fry, pattern: held_object, amount: 0.03, feedback: "budge the pan leftwards by 3 cm",
     objective: {coordination: asym_l, terms: [{kind: offset, point: left, direction: left, distance: 0.03}]}}
  - {task: stir_fry, pattern: held_object, feedback: "switch: right hand on the pan handle, left hand doing the stirring",
     objective: {coordination: asym_r, terms: [{kind: coverage, point: spatula.tip, region: pan.surface}]}}
  - {task: stir_fry, variation: near_side, pattern: deixis, feedback: "stick to the half of the pan that's closest to where I'm standing"}
  - {task: stir_fry, variation: right_side, pattern: deixis, feedback: "right, okay, now the right-hand side of the pan only"}
  - {task: stir_fry, variation: left_side, pattern: negation, feedback: "whatever you do, not the right half"}
  - {task: stir_fry, variation: more_food, pattern: negation, feedback: "you're burying the spatula, not so deep, there's loads more food in there now"}
  - {task: stir_fry, variation: small_pan, pattern: negation, feedback: "don't go outside the pan, it's only a little one"}
  - {task: stir_fry, pattern: amount, amount: 0.01, feedback: "stir 1 cm further right",
     objective: {coordination: uni_r, terms: [{kind: offset, point: spatula.tip, direction: right, distance: 0.01, when: all}]}}
  - {task: stir_fry, pattern: amount, amount: 0.004, feedback: "lift the spatula up four millimetres",
     objective: {coordination: uni_r, terms: [{kind: offset, point: spatula.tip, direction: up, distance: 0.004, when: all}]}}
  - {task: stir_fry, pattern: amount, amount: 0.0508, feedback: "do your stirring two inches further from me",
     objective: {coordination: uni_r, terms: [{kind: offset, point: spatula.tip, direction: forward, distance: 0.0508, when: all}]}}
  - {task: stir_fry, variation: tongs_right, pattern: vocabulary, feedback: "the salad tongs are lying in the right side of the pan, keep to the left"}
  - {task: stir_fry, variation: big_pan, pattern: vocabulary, feedback: "it's a really wide sauté pan, your circles need to be much bigger"}
  - {task: stir_fry, variation: egg_left, pattern: vocabulary, feedback: "there's an egg frying on the left edge, so just the right-hand half for stirring"}
  - {task: stir_fry, variation: lid_far, pattern: multi_clause, feedback: "mind the lid propped at the back, and only stir the left side of the pan",
     objective: {coordination: uni_r, terms: [{kind: keep_away, point: spatula.tip, obstacle: lid, margin: 0.05}, {kind: stay_in_region, point: spatula.tip, region: pan.surface.left}, {kind: coverage, point: spatula.tip, region: pan.surface.left}]}}
  - {task: stir_fry, pattern: language, refuse: ko, feedback: "팬의 왼쪽만 저어 주세요"}
  # steak_flip: the left holds the pan, the right flips with a spatula
  - {task: steak_flip, pattern: held_object, amount: 0.0254, feedback: "lift the pan up an inch",
     objective: {coordination: asym_l, terms: [{kind: offset, point: left, direction: up, distance: 0.0254}]}}
  - {task: steak_flip, pattern: held_object, feedback: "pull the pan in toward me a bit while you turn the steak",
     objective: {coordination: asym_l, terms: [{kind: offset, point: left, direction: backward, distance: 0.05}]}}
  - {task: steak_flip, pattern: held_object, feedback: "hold the pan a touch further right",
     objective: {coordination: asym_l, terms: [{kind: offset, point: left, direction: right, distance: 0.05}]}}
  - {task: steak_flip, variation: near_side, pattern: deixis, feedback: "toward me, so it lands on the near side"}
  - {task: steak_flip, variation: right_side, pattern: deixis, feedback: "alright, this time turn it out onto the right-hand half"}
  - {task: steak_flip, pattern: deixis, feedback: "onto the far half, away from where I'm standing",
     objective: {coordination: uni_r, terms: [{kind: offset, point: right, direction: forward, distance: 0.05, when: all}]}}
  - {task: steak_flip, variation: sauce_spot, pattern: negation, feedback: "don't drop it in that gravy puddle, left side instead"}
  - {task: steak_flip, variation: keep_low, pattern: negation, feedback: "not so much height, just a gentle turn close to the pan"}
  - {task: steak_flip, variation: left_side, pattern: negation, feedback: "not the right half, the left one"}
  - {task: steak_flip, pattern: amount, amount: 0.05, feedback: "flip it five centimetres to the left",
     objective: {coordination: uni_r, terms: [{kind: offset, point: right, direction: left, distance: 0.05, when: all}]}}
  - {task: steak_flip, pattern: amount, amount: 0.0254, feedback: "aim an inch further from me on the next flip",
     objective: {coordination: uni_r, terms: [{kind: offset, point: right, direction: forward, distance: 0.0254, when: all}]}}
  - {task: steak_flip, pattern: amount, amount: 0.06, feedback: "go six centimetres higher with the spatula before the turn",
     objective: {coordination: uni_r, terms: [{kind: offset, point: right, direction: up, distance: 0.06}]}}
  - {task: steak_flip, variation: big_steak, pattern: vocabulary, feedback: "it's a massive T-bone and it keeps landing by the far rim, flip it a bit nearer to me"}
  - {task: steak_flip, variation: hood_above, pattern: vocabulary, feedback: "careful of the cooker hood right above, keep the spatula down"}
  - {task: steak_flip, pattern: multi_clause, feedback: "bring the pan down a touch, and land the steak on the half closest to me",
     objective: {coordination: uncoord_bi, terms: [{kind: offset, point: left, direction: down, distance: 0.05}, {kind: offset, point: right, direction: backward, distance: 0.06, when: all}]}}
  - {task: steak_flip, pattern: language, refuse: fi, feedback: "käännä pihvi vähän enemmän vasemmalle, kiitos"}
