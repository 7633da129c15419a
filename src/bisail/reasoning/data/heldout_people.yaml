# Held-out phrasings, round 2 (issue 14): how people who never saw the lexicon talk to the robot.
# Written before any rule that serves them and never used to tune the offline reasoner; the next round
# of tuning needs a new file. Row "offline (held-out, people)" of bisail bench reasoning.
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
  - {task: bowl_shelve, pattern: held_object, feedback: "slide the bowl a little toward me before you set it down",
     objective: {coordination: sym, terms: [{kind: offset, point: bowl.center, direction: backward, distance: 0.05}]}}
  - {task: bowl_shelve, variation: right_side, pattern: held_object, feedback: "carry the bowl over to the right a bit"}
  - {task: bowl_shelve, pattern: deixis, feedback: "all right, now set it down further away from me",
     objective: {coordination: sym, terms: [{kind: offset, point: bowl.center, direction: forward, distance: 0.05}]}}
  - {task: bowl_shelve, variation: left_side, pattern: deixis, feedback: "the shelf is right there, put it on the left end of it"}
  - {task: bowl_shelve, pattern: deixis, feedback: "put the bowl down on the near side of the shelf, by the edge closest to me",
     objective: {coordination: sym, terms: [{kind: offset, point: bowl.center, direction: backward, distance: 0.05}]}}
  - {task: bowl_shelve, pattern: negation, feedback: "anywhere but the upper board",
     objective: {coordination: sym, terms: [{kind: reach, point: bowl.center, target: shelf.lower.space}]}}
  - {task: bowl_shelve, variation: lamp_above, pattern: negation, feedback: "not so high, the lamp is hanging low"}
  - {task: bowl_shelve, variation: top_shelf, pattern: negation, feedback: "don't put it on the bottom shelf, it goes up top"}
  - {task: bowl_shelve, pattern: amount, amount: 0.0762, feedback: "lift it three inches higher as you carry it",
     objective: {coordination: sym, terms: [{kind: offset, point: bowl.center, direction: up, distance: 0.0762}]}}
  - {task: bowl_shelve, pattern: amount, amount: 0.08, feedback: "put it about eight centimetres further to the left",
     objective: {coordination: sym, terms: [{kind: offset, point: bowl.center, direction: left, distance: 0.08}]}}
  - {task: bowl_shelve, pattern: amount, amount: 0.04, feedback: "raise it 4 cm higher on the way",
     objective: {coordination: sym, terms: [{kind: offset, point: bowl.center, direction: up, distance: 0.04}]}}
  - {task: bowl_shelve, variation: top_shelf, pattern: vocabulary, feedback: "the uppermost board please"}
  - {task: bowl_shelve, variation: cup_on_shelf, pattern: vocabulary, feedback: "there's a mug sitting at the rear of the lower shelf"}
  - {task: bowl_shelve, variation: short_bowl, pattern: vocabulary, feedback: "this bowl is quite squat, it's hovering above the board when you let go"}
  - {task: bowl_shelve, variation: carry_higher, pattern: deixis, feedback: "okay that's right, just a tad higher while you move it"}
  - {task: bowl_shelve, variation: vase_in_path, pattern: multi_clause, feedback: "go around the vase and then put it on the top shelf",
     objective: {coordination: sym, terms: [{kind: keep_away, point: bowl.center, obstacle: vase}, {kind: reach, point: bowl.bottom, target: shelf.top.center}]}}
  - {task: bowl_shelve, pattern: language, refuse: fr, feedback: "mets le bol sur l'étagère du haut, s'il te plaît"}
  # pot_place: both hands carry the pot (sym)
  - {task: pot_place, pattern: held_object, feedback: "bring the pot a little closer to me on the burner",
     objective: {coordination: sym, terms: [{kind: offset, point: pot.center, direction: backward, distance: 0.05}]}}
  - {task: pot_place, variation: right_burner, pattern: vocabulary, feedback: "shift the pot over onto the other ring"}
  - {task: pot_place, variation: back_of_burner, pattern: deixis, feedback: "all right, set it on the back part of the burner"}
  - {task: pot_place, variation: back_of_burner, pattern: deixis, feedback: "put it toward the back, away from me"}
  - {task: pot_place, variation: right_burner, pattern: negation, feedback: "no, the opposite burner"}
  - {task: pot_place, variation: pan_on_burner, pattern: negation, feedback: "don't use the left burner, there's a frying pan on it"}
  - {task: pot_place, variation: full_pot, pattern: negation, feedback: "not so high, it's full to the brim"}
  - {task: pot_place, pattern: amount, amount: 0.0508, feedback: "lift it two inches higher over the counter",
     objective: {coordination: sym, terms: [{kind: offset, point: pot.center, direction: up, distance: 0.0508}]}}
  - {task: pot_place, pattern: amount, amount: 0.005, feedback: "set it down half a centimetre lower, it's still hovering",
     objective: {coordination: sym, terms: [{kind: offset, point: pot.center, direction: down, distance: 0.005}]}}
  - {task: pot_place, pattern: amount, amount: 0.12, feedback: "put it twelve centimetres further back",
     objective: {coordination: sym, terms: [{kind: offset, point: pot.center, direction: forward, distance: 0.12}]}}
  - {task: pot_place, pattern: amount, amount: 0.03, feedback: "move it 3 cm toward you",
     objective: {coordination: sym, terms: [{kind: offset, point: pot.center, direction: backward, distance: 0.03}]}}
  - {task: pot_place, variation: range_hood, pattern: vocabulary, feedback: "careful, the extractor fan is hanging right over the stove"}
  - {task: pot_place, variation: kettle_in_path, pattern: vocabulary, feedback: "there's a teapot sitting in your path, go over it"}
  - {task: pot_place, variation: tall_pot, pattern: vocabulary, feedback: "this is a deep stockpot, you're banging its base into the hob"}
  - {task: pot_place, variation: kettle_in_path, pattern: multi_clause, feedback: "lift it over the kettle and then put it down on the right burner",
     objective: {coordination: sym, terms: [{kind: pass_above, point: pot.bottom, obstacle: kettle}, {kind: reach, point: pot.center, target: burner.right.space}]}}
  - {task: pot_place, pattern: language, refuse: de, feedback: "stell den Topf bitte auf die rechte Herdplatte"}
  # plate_wiping: the left holds the plate, the right wipes it
  - {task: plate_wiping, pattern: held_object, feedback: "bring the plate a little toward me while you wipe it",
     objective: {coordination: asym_l, terms: [{kind: offset, point: plate.center, direction: backward, distance: 0.05}]}}
  - {task: plate_wiping, pattern: held_object, feedback: "hold the plate a bit lower",
     objective: {coordination: asym_l, terms: [{kind: offset, point: plate.center, direction: down, distance: 0.05}]}}
  - {task: plate_wiping, variation: faucet_above, pattern: held_object, feedback: "keep the plate further from the tap",
     objective: {coordination: asym_l, terms: [{kind: keep_away, point: plate.center, obstacle: faucet}]}}
  - {task: plate_wiping, pattern: held_object, feedback: "use your other hand for the sponge",
     objective: {coordination: asym_r, terms: [{kind: coverage, point: sponge.bottom, region: plate.surface}]}}
  - {task: plate_wiping, pattern: deixis, feedback: "right, now only do the half that's nearest to me",
     objective: {coordination: uni_r, terms: [{kind: stay_in_region, point: sponge.bottom, region: plate.surface.near}, {kind: coverage, point: sponge.bottom, region: plate.surface.near}]}}
  - {task: plate_wiping, variation: far_half, pattern: deixis, feedback: "clean the side facing away from me"}
  - {task: plate_wiping, variation: left_half, pattern: negation, feedback: "never on the right half"}
  - {task: plate_wiping, variation: right_half, pattern: negation, feedback: "don't bother with the left half"}
  - {task: plate_wiping, variation: faucet_above, pattern: negation, feedback: "not the part under the tap"}
  - {task: plate_wiping, pattern: amount, amount: 0.03, feedback: "move the sponge three centimetres to the left",
     objective: {coordination: uni_r, terms: [{kind: offset, point: sponge.bottom, direction: left, distance: 0.03}]}}
  - {task: plate_wiping, pattern: amount, amount: 0.003, feedback: "press the sponge a few millimetres lower",
     objective: {coordination: uni_r, terms: [{kind: offset, point: sponge.bottom, direction: down, distance: 0.003}]}}
  - {task: plate_wiping, variation: big_plate, pattern: vocabulary, feedback: "scrub right up to its border, it's a wide dish"}
  - {task: plate_wiping, variation: small_plate, pattern: vocabulary, feedback: "the dish is tiny, you keep running off it"}
  - {task: plate_wiping, variation: cup_on_plate, pattern: vocabulary, feedback: "there's a mug sitting on the left of the plate, work around it on the other half"}
  - {task: plate_wiping, pattern: multi_clause, feedback: "lower the plate a little and wipe further to the left",
     objective: {coordination: uncoord_bi, terms: [{kind: offset, point: plate.center, direction: down, distance: 0.05}, {kind: offset, point: sponge.bottom, direction: left, distance: 0.05}]}}
  - {task: plate_wiping, pattern: language, refuse: es, feedback: "limpia solo la mitad izquierda del plato, por favor"}
  # vegetable_cutting: the left holds the carrot, the right cuts
  - {task: vegetable_cutting, pattern: held_object, feedback: "slide the carrot a bit toward me before you cut",
     objective: {coordination: asym_l, terms: [{kind: offset, point: left, direction: backward, distance: 0.05}]}}
  - {task: vegetable_cutting, pattern: held_object, feedback: "hold the carrot a little further to the left",
     objective: {coordination: asym_l, terms: [{kind: offset, point: left, direction: left, distance: 0.05}]}}
  - {task: vegetable_cutting, pattern: held_object, feedback: "hold the carrot with your right hand and cut with the left",
     objective: {coordination: asym_r, terms: [{kind: reach, point: knife.edge, target: board.top, when: any}]}}
  - {task: vegetable_cutting, variation: near_tip, pattern: deixis, feedback: "the carrot is right there, just cut closer to its pointy end"}
  - {task: vegetable_cutting, variation: thin_slices, pattern: deixis, feedback: "all right, make the slices thinner now"}
  - {task: vegetable_cutting, variation: thin_carrot, pattern: negation, feedback: "stop before the blade touches the board, it's a skinny one"}
  - {task: vegetable_cutting, variation: thin_slices, pattern: negation, feedback: "not so thick, make the pieces slimmer"}
  - {task: vegetable_cutting, variation: second_carrot, pattern: negation, feedback: "don't touch the spare carrot lying next to it"}
  - {task: vegetable_cutting, pattern: amount, amount: 0.002, feedback: "cut two millimetres thinner",
     objective: {coordination: uni_r, terms: [{kind: offset, point: knife.edge, direction: left, distance: 0.002}]}}
  - {task: vegetable_cutting, pattern: amount, amount: 0.005, feedback: "move the knife half a centimetre further right",
     objective: {coordination: uni_r, terms: [{kind: offset, point: knife.edge, direction: right, distance: 0.005}]}}
  - {task: vegetable_cutting, pattern: amount, amount: 0.0254, feedback: "shift the cuts one inch toward the tip",
     objective: {coordination: uni_r, terms: [{kind: offset, point: knife.edge, direction: right, distance: 0.0254}]}}
  - {task: vegetable_cutting, variation: thick_carrot, pattern: vocabulary, feedback: "that one is chunky, slice right down to the board"}
  - {task: vegetable_cutting, variation: jar_beside, pattern: vocabulary, feedback: "there's a spice pot just beside the board, stay clear of it"}
  - {task: vegetable_cutting, variation: peeler_on_board, pattern: vocabulary, feedback: "the veg peeler is lying on the board, cut away from it"}
  - {task: vegetable_cutting, variation: short_carrot, pattern: vocabulary, feedback: "it's a stubby carrot, keep both slices on it"}
  - {task: vegetable_cutting, pattern: language, refuse: it, feedback: "taglia le fette più sottili, per favore"}
  # stir_fry: the left holds the pan, the right stirs
  - {task: stir_fry, pattern: held_object, amount: 0.03, feedback: "slide the frying pan back a few centimetres",
     objective: {coordination: asym_l, terms: [{kind: offset, point: left, direction: forward, distance: 0.03}]}}
  - {task: stir_fry, pattern: held_object, feedback: "bring the pan closer to me while you stir",
     objective: {coordination: asym_l, terms: [{kind: offset, point: left, direction: backward, distance: 0.05}]}}
  - {task: stir_fry, pattern: held_object, feedback: "hold the pan a little higher",
     objective: {coordination: asym_l, terms: [{kind: offset, point: left, direction: up, distance: 0.05}]}}
  - {task: stir_fry, pattern: held_object, feedback: "use your other hand for the spatula",
     objective: {coordination: asym_r, terms: [{kind: coverage, point: spatula.tip, region: pan.surface}]}}
  - {task: stir_fry, variation: near_side, pattern: deixis, feedback: "stir on the side closest to me"}
  - {task: stir_fry, pattern: deixis, feedback: "all right, now work the part of the pan furthest from me",
     objective: {coordination: uni_r, terms: [{kind: stay_in_region, point: spatula.tip, region: pan.surface.far}, {kind: coverage, point: spatula.tip, region: pan.surface.far}]}}
  - {task: stir_fry, variation: left_side, pattern: negation, feedback: "keep out of the right half of the pan"}
  - {task: stir_fry, variation: egg_left, pattern: negation, feedback: "stay off the left, there's an egg"}
  - {task: stir_fry, variation: more_food, pattern: negation, feedback: "don't dig so deep, the pan is piled high"}
  - {task: stir_fry, pattern: amount, amount: 0.01, feedback: "stir one centimetre higher",
     objective: {coordination: uni_r, terms: [{kind: offset, point: spatula.tip, direction: up, distance: 0.01}]}}
  - {task: stir_fry, pattern: amount, amount: 0.008, feedback: "move the spatula eight millimetres to the right",
     objective: {coordination: uni_r, terms: [{kind: offset, point: spatula.tip, direction: right, distance: 0.008}]}}
  - {task: stir_fry, variation: big_pan, pattern: vocabulary, feedback: "make broader circles, it's a wok"}
  - {task: stir_fry, variation: small_pan, pattern: vocabulary, feedback: "you're going over the lip of this little skillet"}
  - {task: stir_fry, variation: lid_far, pattern: vocabulary, feedback: "the cover is lying at the back, stir near the front"}
  - {task: stir_fry, pattern: multi_clause, feedback: "lower the pan a little and separately stir more on the right",
     objective: {coordination: uncoord_bi, terms: [{kind: offset, point: left, direction: down, distance: 0.05}, {kind: coverage, point: spatula.tip, region: pan.surface.right}]}}
  - {task: stir_fry, pattern: language, refuse: pt, feedback: "mexa só do lado esquerdo da frigideira, por favor"}
  # steak_flip: the left holds the pan, the right flips with a spatula
  - {task: steak_flip, pattern: held_object, feedback: "hold the pan a bit closer to me",
     objective: {coordination: asym_l, terms: [{kind: offset, point: left, direction: backward, distance: 0.05}]}}
  - {task: steak_flip, pattern: held_object, feedback: "lift the pan up a little while you flip",
     objective: {coordination: asym_l, terms: [{kind: offset, point: left, direction: up, distance: 0.05}]}}
  - {task: steak_flip, pattern: held_object, amount: 0.03, feedback: "move the pan three centimetres to the right so the steak lands in it",
     objective: {coordination: asym_l, terms: [{kind: offset, point: left, direction: right, distance: 0.03}]}}
  - {task: steak_flip, variation: near_side, pattern: deixis, feedback: "flip it toward the near edge, the one by me"}
  - {task: steak_flip, variation: left_side, pattern: deixis, feedback: "all right, now flip it onto the left part of the pan"}
  - {task: steak_flip, pattern: deixis, feedback: "land it away from me, toward the back of the pan",
     objective: {coordination: uni_r, terms: [{kind: offset, point: right, direction: forward, distance: 0.045}]}}
  - {task: steak_flip, variation: keep_low, pattern: negation, feedback: "not so high, it's just a thin steak"}
  - {task: steak_flip, variation: shaker_in_pan, pattern: negation, feedback: "don't flip it onto the salt shaker"}
  - {task: steak_flip, variation: left_side, pattern: negation, feedback: "never on the right half of the pan"}
  - {task: steak_flip, pattern: amount, amount: 0.12, feedback: "lift the spatula 12 cm higher before turning it",
     objective: {coordination: uni_r, terms: [{kind: offset, point: right, direction: up, distance: 0.12}]}}
  - {task: steak_flip, pattern: amount, amount: 0.02, feedback: "flip it two centimetres further to the right",
     objective: {coordination: uni_r, terms: [{kind: offset, point: right, direction: right, distance: 0.02}]}}
  - {task: steak_flip, pattern: amount, amount: 0.0254, feedback: "bring the spatula back about an inch",
     objective: {coordination: uni_r, terms: [{kind: offset, point: right, direction: backward, distance: 0.0254}]}}
  - {task: steak_flip, variation: big_steak, pattern: vocabulary, feedback: "it's a hefty cut of meat and it lands on the rim, aim for the centre"}
  - {task: steak_flip, variation: hood_above, pattern: vocabulary, feedback: "the extractor is just above, don't bump into it"}
  - {task: steak_flip, variation: sauce_spot, pattern: vocabulary, feedback: "there's a puddle of sauce in the pan, put the steak on the left"}
  - {task: steak_flip, variation: thick_steak, pattern: vocabulary, feedback: "this steak is really thick, give it more clearance to turn"}
  - {task: steak_flip, pattern: language, refuse: de, feedback: "dreh das Steak bitte etwas weiter nach links"}
