# Held-out phrasings, round 5 (issue 14): how people who never saw the lexicon or the reasoner's rules
# talk to the robot. Written blind, before any rule that serves them, and never used to tune the offline
# reasoner; the next round of tuning needs a new file.
#
# Each item: task; variation (the scene, nominal when absent, and the annotated objective when no
# `objective` is given); pattern (issue 14's failure patterns: held_object, deixis, negation, amount,
# vocabulary, language; multi_clause for requests of several clauses); feedback; optionally
# `objective` (the annotation, when no variation states it), `amount` (metres: every offset term of the
# annotated direction must move within 30% of it) and `refuse` (a language code: the only right
# answer is a one-line refusal that names that language).
#
# Conventions: forward = away from the person, backward = toward the person; an offset with no stated
# amount moves 0.05; a held object moves by its held point (bowl.center, pot.center, plate.center) or,
# where the scene names none, by the holder arm (`left`); the same action done elsewhere (wiping,
# cutting both cuts, stirring, flipping from another place) is an offset with `when: all`, putting
# something elsewhere (or the second cut) one at the end.
version: 1
items:
  # bowl_shelve: both hands carry the bowl (sym)
  - {task: bowl_shelve, pattern: held_object, feedback: "nudge the bowl a touch to the left as you set it down, keep both hands on it",
     objective: {coordination: sym, terms: [{kind: offset, point: bowl.center, direction: left, distance: 0.05}]}}
  - {task: bowl_shelve, variation: carry_higher, pattern: held_object, feedback: "Hmm, the bowl's skimming the table the whole way over. Hold it up higher while you carry it across, would you?"}
  - {task: bowl_shelve, variation: right_side, pattern: held_object, feedback: "Could you carry the bowl over to the right-hand end of the bottom shelf instead, please?"}
  - {task: bowl_shelve, pattern: deixis, feedback: "Right, now push it all the way in to the back of the bottom shelf.",
     objective: {coordination: sym, terms: [{kind: reach, point: bowl.center, target: shelf.lower.back}]}}
  - {task: bowl_shelve, pattern: deixis, feedback: "set it down a bit nearer to where I'm standing",
     objective: {coordination: sym, terms: [{kind: offset, point: bowl.center, direction: backward, distance: 0.05}]}}
  - {task: bowl_shelve, variation: top_shelf, pattern: deixis, feedback: "all right, this time it goes up there, on the board above"}
  - {task: bowl_shelve, variation: top_shelf, pattern: negation, feedback: "No, no, not the lower one — the other shelf."}
  - {task: bowl_shelve, pattern: negation, feedback: "Don't leave it sitting right on the front lip of the shelf, slide it further in.",
     objective: {coordination: sym, terms: [{kind: offset, point: bowl.center, direction: forward, distance: 0.05}]}}
  - {task: bowl_shelve, variation: cup_on_shelf, pattern: negation, feedback: "don't shove it in so far, there's a cup at the back you'll knock"}
  - {task: bowl_shelve, pattern: amount, amount: 0.0381, feedback: "put it down about an inch and a half further left",
     objective: {coordination: sym, terms: [{kind: offset, point: bowl.center, direction: left, distance: 0.0381}]}}
  - {task: bowl_shelve, pattern: amount, amount: 0.06, feedback: "Set it 6cm further back on the shelf, please.",
     objective: {coordination: sym, terms: [{kind: offset, point: bowl.center, direction: forward, distance: 0.06}]}}
  - {task: bowl_shelve, pattern: amount, amount: 0.04, feedback: "pull it forty millimetres toward the front edge of the shelf",
     objective: {coordination: sym, terms: [{kind: offset, point: bowl.center, direction: backward, distance: 0.04}]}}
  - {task: bowl_shelve, variation: ladle_in_bowl, pattern: vocabulary, feedback: "there's a serving ladle standing up in the bowl and it won't clear the board above the bottom shelf, so use the highest board"}
  - {task: bowl_shelve, variation: tall_bowl, pattern: vocabulary, feedback: "careful, it's a deep mixing bowl — its base hangs lower than you think and you're ramming it into the shelf"}
  - {task: bowl_shelve, pattern: language, refuse: da, feedback: "Sæt skålen på den øverste hylde, tak."}
  - {task: bowl_shelve, variation: vase_in_path, pattern: multi_clause, feedback: "go up and over the vase, then slide the bowl to the back of the lower shelf",
     objective: {coordination: sym, terms: [{kind: pass_above, point: bowl.bottom, obstacle: vase, margin: 0.03}, {kind: reach, point: bowl.center, target: shelf.lower.back}]}}
  # pot_place: both hands carry the pot (sym)
  - {task: pot_place, variation: carry_higher, pattern: held_object, feedback: "keep hold of both handles and carry the pot higher on the way to the stove"}
  - {task: pot_place, pattern: held_object, feedback: "ease the pot a little to the right as you lower it, but keep it on the same burner",
     objective: {coordination: sym, terms: [{kind: offset, point: pot.center, direction: right, distance: 0.05}]}}
  - {task: pot_place, pattern: held_object, feedback: "bring the pot in nearer the front of the stove, it's going too far back",
     objective: {coordination: sym, terms: [{kind: offset, point: pot.center, direction: backward, distance: 0.05}]}}
  - {task: pot_place, variation: back_of_burner, pattern: deixis, feedback: "put it on the part of the ring that's farthest away from me"}
  - {task: pot_place, pattern: deixis, feedback: "Yeah, right there's good, only shift it a little to my left.",
     objective: {coordination: sym, terms: [{kind: offset, point: pot.center, direction: left, distance: 0.05}]}}
  - {task: pot_place, variation: right_burner, pattern: deixis, feedback: "the burner on my right-hand side, please"}
  - {task: pot_place, variation: full_pot, pattern: negation, feedback: "don't hoist it up like that, it's brimming with stew — keep it low the whole way across"}
  - {task: pot_place, variation: right_burner, pattern: negation, feedback: "anything but the left burner today"}
  - {task: pot_place, variation: pan_on_burner, pattern: negation, feedback: "don't plonk it on top of the skillet, use the empty burner"}
  - {task: pot_place, pattern: amount, amount: 0.003, feedback: "it's still hovering over the ring, bring it down another three millimetres",
     objective: {coordination: sym, terms: [{kind: offset, point: pot.center, direction: down, distance: 0.003}]}}
  - {task: pot_place, pattern: amount, amount: 0.015, feedback: "slide it 1.5cm left",
     objective: {coordination: sym, terms: [{kind: offset, point: pot.center, direction: left, distance: 0.015}]}}
  - {task: pot_place, pattern: amount, amount: 0.0127, feedback: "um, half an inch nearer the front of the stove please",
     objective: {coordination: sym, terms: [{kind: offset, point: pot.center, direction: backward, distance: 0.0127}]}}
  - {task: pot_place, variation: kettle_in_path, pattern: vocabulary, feedback: "There's an electric kettle between you and the cooker. Take the pot up and over it."}
  - {task: pot_place, variation: short_pot, pattern: vocabulary, feedback: "this is just a little milk pan, lower it right down onto the hob instead of letting it drop"}
  - {task: pot_place, pattern: language, refuse: el, feedback: "Βάλε την κατσαρόλα στο δεξί μάτι, σε παρακαλώ."}
  - {task: pot_place, variation: range_hood, pattern: multi_clause, feedback: "keep the rim below the extractor hood, and put it on the right-hand burner this time",
     objective: {coordination: sym, terms: [{kind: keep_away, point: pot.rim, obstacle: hood, margin: 0.03}, {kind: reach, point: pot.center, target: burner.right.space}]}}
  # plate_wiping: the left holds the plate, the right wipes it
  - {task: plate_wiping, pattern: held_object, feedback: "hold the plate up a bit higher so I can see you scrub it",
     objective: {coordination: asym_l, terms: [{kind: offset, point: plate.center, direction: up, distance: 0.05}]}}
  - {task: plate_wiping, pattern: held_object, feedback: "move the plate a little further away from me while you clean it",
     objective: {coordination: asym_l, terms: [{kind: offset, point: plate.center, direction: forward, distance: 0.05}]}}
  - {task: plate_wiping, pattern: held_object, feedback: "swap hands — plate in your right, sponge in your left",
     objective: {coordination: asym_r, terms: [{kind: coverage, point: sponge.bottom, region: plate.surface}]}}
  - {task: plate_wiping, pattern: deixis, feedback: "Only scrub the front half, the half facing me.",
     objective: {coordination: uni_r, terms: [{kind: stay_in_region, point: sponge.bottom, region: plate.surface.near}, {kind: coverage, point: sponge.bottom, region: plate.surface.near}]}}
  - {task: plate_wiping, variation: far_half, pattern: deixis, feedback: "the far side's still grubby, just do that half"}
  - {task: plate_wiping, variation: right_half, pattern: deixis, feedback: "All right, that'll do for the left; now just the right-hand half."}
  - {task: plate_wiping, variation: left_half, pattern: negation, feedback: "anywhere but the right-hand side"}
  - {task: plate_wiping, variation: knife_on_plate, pattern: negation, feedback: "mind the knife, don't scrub over it — do the half without it"}
  - {task: plate_wiping, variation: small_plate, pattern: negation, feedback: "don't wander off the edge, this one's only a saucer"}
  - {task: plate_wiping, pattern: amount, amount: 0.02, feedback: "hold the plate two centimetres higher",
     objective: {coordination: asym_l, terms: [{kind: offset, point: plate.center, direction: up, distance: 0.02}]}}
  - {task: plate_wiping, pattern: amount, amount: 0.015, feedback: "wipe about 15 mm further toward the back",
     objective: {coordination: uni_r, terms: [{kind: offset, point: sponge.bottom, direction: forward, distance: 0.015, when: all}]}}
  - {task: plate_wiping, pattern: amount, amount: 0.003175, feedback: "press the sponge down an eighth of an inch more",
     objective: {coordination: uni_r, terms: [{kind: offset, point: sponge.bottom, direction: down, distance: 0.003175, when: all}]}}
  - {task: plate_wiping, variation: long_platter, pattern: vocabulary, feedback: "it's one of those long rectangular serving trays, you're missing both ends"}
  - {task: plate_wiping, variation: big_plate, pattern: vocabulary, feedback: "this is a big charger plate, you're only doing the middle — get the outer ring too"}
  - {task: plate_wiping, pattern: language, refuse: uk, feedback: "Витри, будь ласка, тільки праву половину тарілки."}
  - {task: plate_wiping, variation: faucet_above, pattern: multi_clause, feedback: "just wipe the bit nearest me, and keep your hand well clear of the tap hanging over the back"}
  # vegetable_cutting: the left holds the carrot, the right cuts
  - {task: vegetable_cutting, pattern: held_object, feedback: "Slide the carrot a little way to the right with the hand that's holding it, then cut.",
     objective: {coordination: asym_l, terms: [{kind: offset, point: left, direction: right, distance: 0.05}]}}
  - {task: vegetable_cutting, pattern: held_object, feedback: "Let your left hand do the knife work and keep the carrot pinned with the right.",
     objective: {coordination: asym_r, terms: [{kind: reach, point: knife.edge, target: board.top, when: any}]}}
  - {task: vegetable_cutting, pattern: held_object, feedback: "the carrot should sit a bit further over toward the far edge of the board, move it with your holding hand",
     objective: {coordination: asym_l, terms: [{kind: offset, point: left, direction: forward, distance: 0.05}]}}
  - {task: vegetable_cutting, variation: thick_slices, pattern: deixis, feedback: "all right, now make them a bit chunkier"}
  - {task: vegetable_cutting, variation: near_tip, pattern: deixis, feedback: "right, good — now do both cuts further along toward the tip"}
  - {task: vegetable_cutting, variation: thin_slices, pattern: deixis, feedback: "make the second cut right next to the first one, I want a thinner slice"}
  - {task: vegetable_cutting, variation: thin_slices, pattern: negation, feedback: "Those slices are way too fat. Don't make them that wide."}
  - {task: vegetable_cutting, variation: peeler_on_board, pattern: negation, feedback: "don't bring the knife down on the peeler, it's lying where your first cut goes"}
  - {task: vegetable_cutting, variation: thick_carrot, pattern: negation, feedback: "you're not going all the way through, it's a fat one, don't stop short of the board"}
  - {task: vegetable_cutting, pattern: amount, amount: 0.015, feedback: "make the second cut a centimetre and a half closer to the first",
     objective: {coordination: uni_r, terms: [{kind: offset, point: knife.edge, direction: left, distance: 0.015}]}}
  - {task: vegetable_cutting, pattern: amount, amount: 0.005, feedback: "shift both cuts five millimetres toward the tip",
     objective: {coordination: uni_r, terms: [{kind: offset, point: knife.edge, direction: right, distance: 0.005, when: all}]}}
  - {task: vegetable_cutting, pattern: amount, amount: 0.01905, feedback: "slide the carrot three-quarters of an inch to the right before you start",
     objective: {coordination: asym_l, terms: [{kind: offset, point: left, direction: right, distance: 0.01905}]}}
  - {task: vegetable_cutting, variation: jar_beside, pattern: vocabulary, feedback: "there's a little spice bottle standing on the board beside where you cut, don't clip it"}
  - {task: vegetable_cutting, variation: short_carrot, pattern: vocabulary, feedback: "this is a baby carrot, you're slicing off the end of it"}
  - {task: vegetable_cutting, pattern: language, refuse: hi, feedback: "कृपया गाजर के टुकड़े थोड़े पतले काटो।"}
  - {task: vegetable_cutting, variation: second_carrot, pattern: multi_clause, feedback: "stay away from the spare carrot, and make the slices thicker too",
     objective: {coordination: uni_r, terms: [{kind: keep_away, point: knife.edge, obstacle: carrot2, margin: 0.06}, {kind: offset, point: knife.edge, direction: right, distance: 0.02}, {kind: reach, point: knife.edge, target: board.top, when: any, tolerance: 0.006}]}}
  # stir_fry: the left holds the pan, the right stirs
  - {task: stir_fry, pattern: held_object, feedback: "move the pan over to the left a little, but keep stirring",
     objective: {coordination: asym_l, terms: [{kind: offset, point: left, direction: left, distance: 0.05}]}}
  - {task: stir_fry, pattern: held_object, feedback: "lower the pan a touch",
     objective: {coordination: asym_l, terms: [{kind: offset, point: left, direction: down, distance: 0.05}]}}
  - {task: stir_fry, pattern: held_object, feedback: "swap: pan in the right hand, spatula in the left",
     objective: {coordination: asym_r, terms: [{kind: coverage, point: spatula.tip, region: pan.surface}]}}
  - {task: stir_fry, pattern: deixis, feedback: "Stir over on the far side, away from me, and leave the front alone.",
     objective: {coordination: uni_r, terms: [{kind: stay_in_region, point: spatula.tip, region: pan.surface.far}, {kind: coverage, point: spatula.tip, region: pan.surface.far}]}}
  - {task: stir_fry, variation: near_side, pattern: deixis, feedback: "just the half nearest where I'm standing"}
  - {task: stir_fry, variation: left_side, pattern: deixis, feedback: "all right, only the left-hand side now"}
  - {task: stir_fry, variation: right_side, pattern: negation, feedback: "anywhere but the left half"}
  - {task: stir_fry, variation: tongs_right, pattern: negation, feedback: "don't knock the tongs lying across the right side, stir where they aren't"}
  - {task: stir_fry, variation: lid_far, pattern: negation, feedback: "keep out of the back half — the lid's leaning over it"}
  - {task: stir_fry, pattern: amount, amount: 0.0381, feedback: "raise the pan one and a half inches",
     objective: {coordination: asym_l, terms: [{kind: offset, point: left, direction: up, distance: 0.0381}]}}
  - {task: stir_fry, pattern: amount, amount: 0.02, feedback: "stir 2 cm further to the left",
     objective: {coordination: uni_r, terms: [{kind: offset, point: spatula.tip, direction: left, distance: 0.02, when: all}]}}
  - {task: stir_fry, pattern: amount, amount: 0.005, feedback: "bring the spatula five millimetres closer to me",
     objective: {coordination: uni_r, terms: [{kind: offset, point: spatula.tip, direction: backward, distance: 0.005, when: all}]}}
  - {task: stir_fry, variation: small_pan, pattern: vocabulary, feedback: "that's a tiny omelette pan, keep your circles inside it"}
  - {task: stir_fry, variation: more_food, pattern: vocabulary, feedback: "loads of noodles in there today, the food comes up much higher, so skim over the top of it"}
  - {task: stir_fry, pattern: language, refuse: vi, feedback: "Chỉ đảo ở phía bên trái của chảo thôi nhé."}
  - {task: stir_fry, pattern: multi_clause, feedback: "bring the pan in toward me a little and stir a bit further left",
     objective: {coordination: uncoord_bi, terms: [{kind: offset, point: left, direction: backward, distance: 0.05}, {kind: offset, point: spatula.tip, direction: left, distance: 0.05, when: all}]}}
  # steak_flip: the left holds the pan, the right flips with a spatula
  - {task: steak_flip, pattern: held_object, feedback: "shift the pan away from me a bit",
     objective: {coordination: asym_l, terms: [{kind: offset, point: left, direction: forward, distance: 0.05}]}}
  - {task: steak_flip, pattern: held_object, feedback: "bring the pan down a little while you turn the steak",
     objective: {coordination: asym_l, terms: [{kind: offset, point: left, direction: down, distance: 0.05}]}}
  - {task: steak_flip, pattern: held_object, feedback: "ease the pan a touch to the left",
     objective: {coordination: asym_l, terms: [{kind: offset, point: left, direction: left, distance: 0.05}]}}
  - {task: steak_flip, variation: near_side, pattern: deixis, feedback: "Turn it so it ends up on my half of the pan, the near one."}
  - {task: steak_flip, variation: left_side, pattern: deixis, feedback: "right, now land it on the left-hand side"}
  - {task: steak_flip, pattern: deixis, feedback: "all right, this time flip it onto the half of the pan away from me",
     objective: {coordination: uni_r, terms: [{kind: offset, point: right, direction: forward, distance: 0.05, when: all}]}}
  - {task: steak_flip, variation: sauce_spot, pattern: negation, feedback: "whatever you do, don't land it in the sauce"}
  - {task: steak_flip, variation: hood_above, pattern: negation, feedback: "don't raise the spatula up into the cooker hood after you flip"}
  - {task: steak_flip, variation: right_side, pattern: negation, feedback: "No, not the left half — I meant the right."}
  - {task: steak_flip, pattern: amount, amount: 0.04, feedback: "flip it 4 centimeters nearer to me",
     objective: {coordination: uni_r, terms: [{kind: offset, point: right, direction: backward, distance: 0.04, when: all}]}}
  - {task: steak_flip, pattern: amount, amount: 0.0127, feedback: "lift the pan half an inch",
     objective: {coordination: asym_l, terms: [{kind: offset, point: left, direction: up, distance: 0.0127}]}}
  - {task: steak_flip, pattern: amount, amount: 0.015, feedback: "move the spatula fifteen millimetres to the left before flipping",
     objective: {coordination: uni_r, terms: [{kind: offset, point: right, direction: left, distance: 0.015, when: all}]}}
  - {task: steak_flip, variation: big_steak, pattern: vocabulary, feedback: "it's a big T-bone and it keeps landing by the far rim, get it back into the middle"}
  - {task: steak_flip, variation: keep_low, pattern: vocabulary, feedback: "keep the turner low over the skillet, the fat is spitting"}
  - {task: steak_flip, pattern: language, refuse: ca, feedback: "Gira el bistec una mica més cap a l'esquerra, si us plau."}
  - {task: steak_flip, variation: hood_above, pattern: multi_clause, feedback: "stay well under the hood, and land the steak on the left half",
     objective: {coordination: uni_r, terms: [{kind: keep_away, point: spatula.center, obstacle: hood, margin: 0.06}, {kind: keep_away, point: right, obstacle: hood, margin: 0.06}, {kind: offset, point: right, direction: left, distance: 0.045, when: all}]}}
