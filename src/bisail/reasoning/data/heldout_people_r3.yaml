# Held-out phrasings, round 3: how people who never saw the lexicon talk to the robot. Written blind,
# before any rule that serves them (its writer read neither the offline reasoner nor its lexicon), and
# never used to tune the offline reasoner; a later round of tuning needs a new file. Other people and
# other wording than round 2 (heldout_people.yaml).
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
  - {task: bowl_shelve, variation: left_side, pattern: held_object, feedback: "scoot the bowl over to the left before you lower it onto the board"}
  - {task: bowl_shelve, variation: carry_higher, pattern: held_object, feedback: "keep the bowl up higher while you've got it in your hands, then shelve it as usual"}
  - {task: bowl_shelve, pattern: held_object, feedback: "bring the bowl nearer to me when you set it down, it's ending up too close to the back panel",
     objective: {coordination: sym, terms: [{kind: offset, point: bowl.center, direction: backward, distance: 0.05}]}}
  - {task: bowl_shelve, variation: top_shelf, pattern: deixis, feedback: "right, looks good, but the top board this time"}
  - {task: bowl_shelve, variation: right_side, pattern: deixis, feedback: "set it down on the right-hand end of the shelf"}
  - {task: bowl_shelve, variation: left_side, pattern: deixis, feedback: "over on the left, right by the end of the board"}
  - {task: bowl_shelve, variation: top_shelf, pattern: negation, feedback: "no, the other shelf"}
  - {task: bowl_shelve, variation: vase_in_path, pattern: negation, feedback: "don't clip that vase on the way across, go over the top of it"}
  - {task: bowl_shelve, variation: lamp_above, pattern: negation, feedback: "not so high this time, you nearly hit the pendant light"}
  - {task: bowl_shelve, pattern: amount, amount: 0.02, feedback: "set it down 2 cm more to the right",
     objective: {coordination: sym, terms: [{kind: offset, point: bowl.center, direction: right, distance: 0.02}]}}
  - {task: bowl_shelve, pattern: amount, amount: 0.0254, feedback: "an inch closer to me when you put it down, please",
     objective: {coordination: sym, terms: [{kind: offset, point: bowl.center, direction: backward, distance: 0.0254}]}}
  - {task: bowl_shelve, pattern: amount, amount: 0.015, feedback: "hmm, fifteen millimetres further left than last time",
     objective: {coordination: sym, terms: [{kind: offset, point: bowl.center, direction: left, distance: 0.015}]}}
  - {task: bowl_shelve, variation: tall_bowl, pattern: vocabulary, feedback: "this one's a proper deep bowl, its bottom is hitting the wood before you let go"}
  - {task: bowl_shelve, variation: ladle_in_bowl, pattern: vocabulary, feedback: "the serving spoon sticking up out of it won't clear the board overhead, use the highest shelf instead"}
  - {task: bowl_shelve, variation: lamp_above, pattern: multi_clause, feedback: "stay under the light and put it on the right side of the bottom shelf",
     objective: {coordination: sym, terms: [{kind: keep_away, point: bowl.rim, obstacle: lamp, margin: 0.03}, {kind: reach, point: bowl.center, target: shelf.lower.right}]}}
  - {task: bowl_shelve, pattern: language, refuse: nl, feedback: "zet de kom alsjeblieft op de bovenste plank"}
  # pot_place: both hands carry the pot (sym)
  - {task: pot_place, variation: carry_higher, pattern: held_object, feedback: "get the pot up higher off the counter while you carry it, then down onto the ring"}
  - {task: pot_place, pattern: held_object, feedback: "shuffle the pot a little to the left when you put it on the burner",
     objective: {coordination: sym, terms: [{kind: offset, point: pot.center, direction: left, distance: 0.05}]}}
  - {task: pot_place, pattern: held_object, feedback: "pull the pot in toward me a little, it's sitting too far back on the hob",
     objective: {coordination: sym, terms: [{kind: offset, point: pot.center, direction: backward, distance: 0.05}]}}
  - {task: pot_place, variation: back_of_burner, pattern: deixis, feedback: "all right, now shove it more to the far side of the burner"}
  - {task: pot_place, variation: right_burner, pattern: deixis, feedback: "right, switch to the ring on the right, that's the one that's actually lit"}
  - {task: pot_place, variation: full_pot, pattern: deixis, feedback: "it's right to the brim with stock, so keep it low and steady on the way over"}
  - {task: pot_place, variation: right_burner, pattern: negation, feedback: "no no, the other one"}
  - {task: pot_place, variation: range_hood, pattern: negation, feedback: "not so high, there's a cooker hood hanging over the front of the stove"}
  - {task: pot_place, variation: pan_on_burner, pattern: negation, feedback: "anywhere but the left ring, my frying pan's sitting there"}
  - {task: pot_place, pattern: amount, amount: 0.02, feedback: "could you put it down two centimetres further left",
     objective: {coordination: sym, terms: [{kind: offset, point: pot.center, direction: left, distance: 0.02}]}}
  - {task: pot_place, pattern: amount, amount: 0.0381, feedback: "set it an inch and a half further away from me",
     objective: {coordination: sym, terms: [{kind: offset, point: pot.center, direction: forward, distance: 0.0381}]}}
  - {task: pot_place, pattern: amount, amount: 0.03, feedback: "move it three centimetres toward the middle of the stove",
     objective: {coordination: sym, terms: [{kind: offset, point: pot.center, direction: right, distance: 0.03}]}}
  - {task: pot_place, variation: short_pot, pattern: vocabulary, feedback: "this is just a little milk pan, it's shallower, you're letting go of it too early"}
  - {task: pot_place, variation: kettle_in_path, pattern: vocabulary, feedback: "mind the kettle standing between you and the cooker, take the pot up and over it"}
  - {task: pot_place, variation: range_hood, pattern: multi_clause, feedback: "keep it low under the hood and put it on the right-hand ring",
     objective: {coordination: sym, terms: [{kind: keep_away, point: pot.rim, obstacle: hood, margin: 0.03}, {kind: reach, point: pot.center, target: burner.right.space}]}}
  - {task: pot_place, pattern: language, refuse: sv, feedback: "ställ kastrullen på den högra plattan, tack"}
  # plate_wiping: the left holds the plate, the right wipes it
  - {task: plate_wiping, pattern: held_object, feedback: "raise the plate up a bit while you scrub it",
     objective: {coordination: asym_l, terms: [{kind: offset, point: plate.center, direction: up, distance: 0.05}]}}
  - {task: plate_wiping, pattern: held_object, feedback: "move the plate over to the left a little and keep wiping",
     objective: {coordination: asym_l, terms: [{kind: offset, point: plate.center, direction: left, distance: 0.05}]}}
  - {task: plate_wiping, pattern: held_object, feedback: "swap hands: the right one holds the plate, the left one does the scrubbing",
     objective: {coordination: asym_r, terms: [{kind: coverage, point: sponge.bottom, region: plate.surface}]}}
  - {task: plate_wiping, variation: left_half, pattern: deixis, feedback: "right, now the left half only"}
  - {task: plate_wiping, variation: far_half, pattern: deixis, feedback: "the far side of the plate please, the bit away from me"}
  - {task: plate_wiping, pattern: deixis, feedback: "only wipe on my side of the plate",
     objective: {coordination: uni_r, terms: [{kind: stay_in_region, point: sponge.bottom, region: plate.surface.near}, {kind: coverage, point: sponge.bottom, region: plate.surface.near}]}}
  - {task: plate_wiping, variation: right_half, pattern: negation, feedback: "anywhere but the left half"}
  - {task: plate_wiping, variation: far_half, pattern: negation, feedback: "don't touch the near half, just the back"}
  - {task: plate_wiping, variation: knife_on_plate, pattern: negation, feedback: "don't go near that knife on the plate, wipe the other half"}
  - {task: plate_wiping, pattern: amount, amount: 0.02, feedback: "shift the sponge over 2 cm to the right",
     objective: {coordination: uni_r, terms: [{kind: offset, point: sponge.bottom, direction: right, distance: 0.02}]}}
  - {task: plate_wiping, pattern: amount, amount: 0.005, feedback: "press down about five millimetres harder",
     objective: {coordination: uni_r, terms: [{kind: offset, point: sponge.bottom, direction: down, distance: 0.005}]}}
  - {task: plate_wiping, pattern: amount, amount: 0.0254, feedback: "wipe an inch further away from me",
     objective: {coordination: uni_r, terms: [{kind: offset, point: sponge.bottom, direction: forward, distance: 0.0254}]}}
  - {task: plate_wiping, variation: long_platter, pattern: vocabulary, feedback: "it's a long serving tray, get right out to both ends"}
  - {task: plate_wiping, variation: small_plate, pattern: vocabulary, feedback: "it's only a side plate, smaller strokes so you don't slide off the edge"}
  - {task: plate_wiping, pattern: multi_clause, feedback: "hold the plate a bit higher and only clean its right half",
     objective: {coordination: uncoord_bi, terms: [{kind: offset, point: plate.center, direction: up, distance: 0.05}, {kind: stay_in_region, point: sponge.bottom, region: plate.surface.right}, {kind: coverage, point: sponge.bottom, region: plate.surface.right}]}}
  - {task: plate_wiping, pattern: language, refuse: pl, feedback: "wytrzyj tylko prawą połowę talerza, proszę"}
  # vegetable_cutting: the left holds the carrot, the right cuts
  - {task: vegetable_cutting, pattern: held_object, feedback: "push the carrot a little further away from me before slicing",
     objective: {coordination: asym_l, terms: [{kind: offset, point: left, direction: forward, distance: 0.05}]}}
  - {task: vegetable_cutting, pattern: held_object, feedback: "shift the carrot to the right a touch",
     objective: {coordination: asym_l, terms: [{kind: offset, point: left, direction: right, distance: 0.05}]}}
  - {task: vegetable_cutting, pattern: held_object, feedback: "let the left hand do the slicing and the right hand hold the carrot",
     objective: {coordination: asym_r, terms: [{kind: reach, point: knife.edge, target: board.top, when: any}]}}
  - {task: vegetable_cutting, variation: near_tip, pattern: deixis, feedback: "right at the very end, by the tip, that's where I want the slices"}
  - {task: vegetable_cutting, variation: thin_slices, pattern: deixis, feedback: "that's right, only make them thinner"}
  - {task: vegetable_cutting, variation: thick_slices, pattern: deixis, feedback: "all right, slices a bit chunkier now"}
  - {task: vegetable_cutting, variation: thick_carrot, pattern: negation, feedback: "don't stop halfway, this carrot's a fat one, down to the board"}
  - {task: vegetable_cutting, variation: thin_carrot, pattern: negation, feedback: "stop short of the board, you're gouging the wood, it's a slim one"}
  - {task: vegetable_cutting, variation: jar_beside, pattern: negation, feedback: "don't knock into the spice jar, start further down toward the tip"}
  - {task: vegetable_cutting, pattern: amount, amount: 0.005, feedback: "make each slice 5 mm thinner",
     objective: {coordination: uni_r, terms: [{kind: offset, point: knife.edge, direction: left, distance: 0.005}]}}
  - {task: vegetable_cutting, pattern: amount, amount: 0.01, feedback: "cut one centimetre closer to the tip",
     objective: {coordination: uni_r, terms: [{kind: offset, point: knife.edge, direction: right, distance: 0.01, when: all}]}}
  - {task: vegetable_cutting, pattern: amount, amount: 0.015, feedback: "thicker slices, an extra centimetre and a half each",
     objective: {coordination: uni_r, terms: [{kind: offset, point: knife.edge, direction: right, distance: 0.015}]}}
  - {task: vegetable_cutting, variation: peeler_on_board, pattern: vocabulary, feedback: "the potato peeler's lying on the chopping board, cut further along toward the tip so you miss it"}
  - {task: vegetable_cutting, variation: second_carrot, pattern: vocabulary, feedback: "there's a second carrot lying alongside, only slice the one your hand's on"}
  - {task: vegetable_cutting, pattern: multi_clause, feedback: "move the carrot over to the left a little, and cut the slices thinner",
     objective: {coordination: uncoord_bi, terms: [{kind: offset, point: left, direction: left, distance: 0.05}, {kind: offset, point: knife.edge, direction: left, distance: 0.013}]}}
  - {task: vegetable_cutting, pattern: language, refuse: tr, feedback: "havucu daha ince dilimle lütfen"}
  # stir_fry: the left holds the pan, the right stirs
  - {task: stir_fry, pattern: held_object, feedback: "lower the pan a touch while you keep stirring",
     objective: {coordination: asym_l, terms: [{kind: offset, point: left, direction: down, distance: 0.05}]}}
  - {task: stir_fry, pattern: held_object, feedback: "move the pan over to the right a little as you stir",
     objective: {coordination: asym_l, terms: [{kind: offset, point: left, direction: right, distance: 0.05}]}}
  - {task: stir_fry, pattern: held_object, feedback: "I'd rather the right arm held the pan and the left one stirred",
     objective: {coordination: asym_r, terms: [{kind: coverage, point: spatula.tip, region: pan.surface}]}}
  - {task: stir_fry, variation: near_side, pattern: deixis, feedback: "right then, front of the pan now, the bit nearest me"}
  - {task: stir_fry, pattern: deixis, feedback: "just stir the far half, away from me",
     objective: {coordination: uni_r, terms: [{kind: stay_in_region, point: spatula.tip, region: pan.surface.far}, {kind: coverage, point: spatula.tip, region: pan.surface.far}]}}
  - {task: stir_fry, variation: left_side, pattern: deixis, feedback: "right, good, now keep to the left of the pan"}
  - {task: stir_fry, variation: right_side, pattern: negation, feedback: "anywhere but the left side of the pan"}
  - {task: stir_fry, variation: tongs_right, pattern: negation, feedback: "don't catch the tongs lying on the right"}
  - {task: stir_fry, variation: lid_far, pattern: negation, feedback: "don't stir up at the back, the lid's leaning there"}
  - {task: stir_fry, pattern: amount, amount: 0.005, feedback: "keep the spatula half a centimetre higher",
     objective: {coordination: uni_r, terms: [{kind: offset, point: spatula.tip, direction: up, distance: 0.005, when: all}]}}
  - {task: stir_fry, pattern: amount, amount: 0.03, feedback: "move the stirring 3 cm to the left",
     objective: {coordination: uni_r, terms: [{kind: offset, point: spatula.tip, direction: left, distance: 0.03, when: all}]}}
  - {task: stir_fry, pattern: amount, amount: 0.0254, feedback: "okay so stir about an inch closer to me",
     objective: {coordination: uni_r, terms: [{kind: offset, point: spatula.tip, direction: backward, distance: 0.0254, when: all}]}}
  - {task: stir_fry, variation: big_pan, pattern: vocabulary, feedback: "this is a huge paella pan, go much wider with it"}
  - {task: stir_fry, variation: egg_left, pattern: vocabulary, feedback: "there's a fried egg over on the left side, don't break the yolk"}
  - {task: stir_fry, pattern: multi_clause, feedback: "bring the pan in a little closer to me, and only stir the half that's furthest away",
     objective: {coordination: uncoord_bi, terms: [{kind: offset, point: left, direction: backward, distance: 0.05}, {kind: stay_in_region, point: spatula.tip, region: pan.surface.far}, {kind: coverage, point: spatula.tip, region: pan.surface.far}]}}
  - {task: stir_fry, pattern: language, refuse: ja, feedback: "フライパンの右側だけを混ぜてください"}
  # steak_flip: the left holds the pan, the right flips with a spatula
  - {task: steak_flip, pattern: held_object, feedback: "lower the pan a little before flipping",
     objective: {coordination: asym_l, terms: [{kind: offset, point: left, direction: down, distance: 0.05}]}}
  - {task: steak_flip, pattern: held_object, feedback: "hold the pan out further away from me",
     objective: {coordination: asym_l, terms: [{kind: offset, point: left, direction: forward, distance: 0.05}]}}
  - {task: steak_flip, pattern: held_object, amount: 0.02, feedback: "can you hold the pan two centimetres further left",
     objective: {coordination: asym_l, terms: [{kind: offset, point: left, direction: left, distance: 0.02}]}}
  - {task: steak_flip, variation: near_side, pattern: deixis, feedback: "drop it onto the bit of the pan nearest me"}
  - {task: steak_flip, variation: left_side, pattern: deixis, feedback: "right, so land it on the left half this time"}
  - {task: steak_flip, variation: small_pan, pattern: deixis, feedback: "it's landing right on the rim, get it into the middle of the pan"}
  - {task: steak_flip, variation: keep_low, pattern: negation, feedback: "not so high, I'm getting spattered with fat"}
  - {task: steak_flip, variation: hood_above, pattern: negation, feedback: "don't bash the spatula into the hood up there"}
  - {task: steak_flip, variation: right_side, pattern: negation, feedback: "no, not the left, the right side of the pan"}
  - {task: steak_flip, pattern: amount, amount: 0.03, feedback: "flip it 3 cm nearer to me",
     objective: {coordination: uni_r, terms: [{kind: offset, point: right, direction: backward, distance: 0.03, when: all}]}}
  - {task: steak_flip, pattern: amount, amount: 0.04, feedback: "four centimetres further left with the flip, please",
     objective: {coordination: uni_r, terms: [{kind: offset, point: right, direction: left, distance: 0.04, when: all}]}}
  - {task: steak_flip, pattern: amount, amount: 0.0254, feedback: "raise the spatula an extra inch before you turn it",
     objective: {coordination: uni_r, terms: [{kind: offset, point: right, direction: up, distance: 0.0254}]}}
  - {task: steak_flip, variation: thick_steak, pattern: vocabulary, feedback: "it's a chunky ribeye, it needs more height to go over"}
  - {task: steak_flip, variation: shaker_in_pan, pattern: vocabulary, feedback: "there's a salt cellar standing in the pan, keep the steak off it"}
  - {task: steak_flip, pattern: multi_clause, feedback: "lift the pan a bit and flip the steak onto the left side",
     objective: {coordination: uncoord_bi, terms: [{kind: offset, point: left, direction: up, distance: 0.05}, {kind: offset, point: right, direction: left, distance: 0.045, when: all}]}}
  - {task: steak_flip, pattern: language, refuse: ru, feedback: "переверни стейк поближе ко мне, пожалуйста"}
