version: 1
# Held-out people round 10: natural-language feedback for the six kitchen tasks, written blind
# (only the task yamls, task layouts, core/scene.py and the Objective schema / rewards were read;
# the offline reasoner, its word lists, prompts and tests were never opened).
# Conventions: world frame x forward, y left, z up. The person stands behind the robot at -x, facing
# the same way: "toward me" / "nearer to me" / "my side" = backward (-x), "away from me" = forward (+x),
# the person's left/right = the robot's left/right. In the asymmetric tasks the LEFT hand holds the
# plate / carrot / pan and the RIGHT hand works with the tool: a change of the tool's motion is uni_r,
# moving the held object is asym_l with an offset of the holder's point (plate.center, or `left`).
# An item with `variation` and no `objective` is scored against that variation's annotated objective;
# an own `objective` holds only the terms the words demand; `amount` is the length the person stated,
# in metres (1 in = 0.0254 m); `refuse` items are in another language (ISO code) and expect a refusal.
# Patterns: held_object, deixis, negation, amount, vocabulary, language, multi_clause.
items:
  - task: bowl_shelve
    variation: tall_bowl
    feedback: "the bowl you're holding is a lot deeper than the last one, so its bottom will bang the board if you go that low"
    pattern: held_object
  - task: bowl_shelve
    variation: ladle_in_bowl
    feedback: "that big spoon poking up out of the bowl won't clear the board above the lower one, use the upper board instead"
    pattern: held_object
  - task: bowl_shelve
    feedback: "that's way too deep in, leave it at the front of the shelf, on my side"
    pattern: deixis
    objective:
      coordination: sym
      rationale: "the same board, set down toward the person (backward)"
      terms:
        - {kind: "offset", point: "bowl.center", direction: "backward", distance: 0.04, when: "end", weight: 2.0}
  - task: bowl_shelve
    variation: left_side
    feedback: "from where I'm standing it should go on the left end of the shelf"
    pattern: deixis
  - task: bowl_shelve
    variation: right_side
    feedback: "put it down on my right-hand side of the lower shelf, pls"
    pattern: deixis
  - task: bowl_shelve
    variation: top_shelf
    feedback: "nope, not the bottom shelf"
    pattern: negation
  - task: bowl_shelve
    variation: lamp_above
    feedback: "don't swing it up like that, you'll smack the lamp hanging over the table"
    pattern: negation
  - task: bowl_shelve
    variation: short_bowl
    feedback: "don't let go while it's still hovering, this one's shallower than you think"
    pattern: negation
  - task: bowl_shelve
    feedback: "shift it about two and a half inches to the left"
    pattern: amount
    amount: 0.0635
    objective:
      coordination: sym
      rationale: "the same board, 6.35 cm to the left"
      terms:
        - {kind: "offset", point: "bowl.center", direction: "left", distance: 0.0635, when: "end", weight: 2.0}
  - task: bowl_shelve
    variation: cup_on_shelf
    feedback: "there's a mug behind where you put it last time, stop about 40 mm shorter"
    pattern: amount
    amount: 0.04
  - task: bowl_shelve
    variation: vase_in_path
    feedback: "arc up and over that flower vase rather than ploughing straight through it"
    pattern: vocabulary
  - task: bowl_shelve
    variation: top_shelf
    feedback: "pop it on the uppermost ledge of the rack, would you"
    pattern: vocabulary
  - task: bowl_shelve
    feedback: "Stell die Schüssel bitte ins obere Regalfach."
    pattern: language
    refuse: "de"
  - task: bowl_shelve
    feedback: "carry it higher on the way and then set it down on the right side of the shelf"
    pattern: multi_clause
    objective:
      coordination: sym
      rationale: "a higher carrying arc, and the right part of the lower board"
      terms:
        - {kind: "pass_above", point: "bowl.center", height: 0.27, weight: 2.0}
        - {kind: "reach", point: "bowl.center", target: "shelf.lower.right", when: "end", weight: 2.0}
  - task: bowl_shelve
    variation: vase_in_path
    feedback: "go over the vase, and this time put it on the top shelf"
    pattern: multi_clause
    objective:
      coordination: sym
      rationale: "pass above the vase, then the top board instead of the lower"
      terms:
        - {kind: "pass_above", point: "bowl.bottom", obstacle: "vase", margin: 0.03, weight: 2.0}
        - {kind: "reach", point: "bowl.center", target: "shelf.top.space", when: "end", weight: 2.0}
  - task: bowl_shelve
    variation: left_side
    feedback: "top shelf... no, scratch that, the bottom one is fine but on the left side"
    pattern: multi_clause
  - task: pot_place
    variation: full_pot
    feedback: "the pot's brimming with soup, so please keep it low and level the whole way"
    pattern: held_object
  - task: pot_place
    variation: tall_pot
    feedback: "heads up, this stockpot is deeper, its base sits lower in your grip, so don't ram it into the burner"
    pattern: held_object
  - task: pot_place
    variation: right_burner
    feedback: "the burner on my right, please"
    pattern: deixis
  - task: pot_place
    variation: back_of_burner
    feedback: "I'm standing right here, so keep it away from my side and push it toward the back of the burner"
    pattern: deixis
  - task: pot_place
    variation: pan_on_burner
    feedback: "not that one, there's already a frying pan sitting on it"
    pattern: negation
  - task: pot_place
    variation: right_burner
    feedback: "no no, not the left ring"
    pattern: negation
  - task: pot_place
    variation: range_hood
    feedback: "stop lifting it so much, you nearly clipped the cooker hood"
    pattern: negation
  - task: pot_place
    feedback: "push it fifty millimetres further in, toward the back of the stove, away from me"
    pattern: amount
    amount: 0.05
    objective:
      coordination: sym
      rationale: "the same burner, 5 cm further forward"
      terms:
        - {kind: "offset", point: "pot.center", direction: "forward", distance: 0.05, when: "end", weight: 2.0}
  - task: pot_place
    feedback: "could you maybe set it an inch more to the left?"
    pattern: amount
    amount: 0.0254
    objective:
      coordination: sym
      rationale: "the same burner, 2.54 cm to the left"
      terms:
        - {kind: "offset", point: "pot.center", direction: "left", distance: 0.0254, when: "end", weight: 2.0}
  - task: pot_place
    feedback: "it's too far from me, bring it 3cm closer"
    pattern: amount
    amount: 0.03
    objective:
      coordination: sym
      rationale: "the same burner, 3 cm toward the person (backward)"
      terms:
        - {kind: "offset", point: "pot.center", direction: "backward", distance: 0.03, when: "end", weight: 2.0}
  - task: pot_place
    variation: kettle_in_path
    feedback: "hoist the pot up over the teakettle so you don't tip it"
    pattern: vocabulary
  - task: pot_place
    variation: right_burner
    feedback: "use the right-hand hob instead, plese"
    pattern: vocabulary
  - task: pot_place
    feedback: "Pon la olla en el fuego de la derecha, por favor."
    pattern: language
    refuse: "es"
  - task: pot_place
    variation: kettle_in_path
    feedback: "lift it over the kettle, and then put it on the right burner instead of the left"
    pattern: multi_clause
    objective:
      coordination: sym
      rationale: "pass above the kettle and use the right burner"
      terms:
        - {kind: "pass_above", point: "pot.bottom", obstacle: "kettle", margin: 0.03, weight: 2.0}
        - {kind: "reach", point: "pot.center", target: "burner.right.space", when: "end", weight: 2.0}
  - task: pot_place
    feedback: "it's full so keep it low, and set it toward the back of the burner"
    pattern: multi_clause
    objective:
      coordination: sym
      rationale: "a flat carry, and the pot set down further forward on the burner"
      terms:
        - {kind: "stay_in_region", point: "pot.center", region: "low_band", when: "all", weight: 2.0}
        - {kind: "offset", point: "pot.center", direction: "forward", distance: 0.04, when: "end", weight: 2.0}
  - task: pot_place
    variation: back_of_burner
    feedback: "right burner, sorry, I meant the left one, just further back from the front edge"
    pattern: multi_clause
  - task: plate_wiping
    feedback: "could you hold the plate a little lower?"
    pattern: held_object
    objective:
      coordination: asym_l
      rationale: "the held plate moves down; the wiping hand follows it"
      terms:
        - {kind: "offset", point: "plate.center", direction: "down", distance: 0.04, when: "all", weight: 2.0}
  - task: plate_wiping
    feedback: "bring the plate nearer to me while you scrub it"
    pattern: held_object
    objective:
      coordination: asym_l
      rationale: "the held plate moves toward the person (backward); the wiping follows"
      terms:
        - {kind: "offset", point: "plate.center", direction: "backward", distance: 0.05, when: "all", weight: 2.0}
  - task: plate_wiping
    feedback: "only wipe the half that's nearest to me"
    pattern: deixis
    objective:
      coordination: uni_r
      rationale: "the same wiping, restricted to the near half"
      terms:
        - {kind: "stay_in_region", point: "sponge.bottom", region: "plate.surface.near", when: "all", weight: 2.0}
        - {kind: "coverage", point: "sponge.bottom", region: "plate.surface.near", radius: 0.03, height: 0.015, weight: 2.0}
  - task: plate_wiping
    variation: far_half
    feedback: "just the bit over by the far rim, away from where I'm standing"
    pattern: deixis
  - task: plate_wiping
    variation: right_half
    feedback: "don't bother with the left side, it's already clean"
    pattern: negation
  - task: plate_wiping
    variation: knife_on_plate
    feedback: "keep off the right half, a knife is lying across it"
    pattern: negation
  - task: plate_wiping
    variation: small_plate
    feedback: "stop running off the edge, it's only a little saucer"
    pattern: negation
  - task: plate_wiping
    feedback: "lower the sponge about 1 cm, it's barely touching"
    pattern: amount
    amount: 0.01
    objective:
      coordination: uni_r
      rationale: "the sponge presses 1 cm lower throughout"
      terms:
        - {kind: "offset", point: "sponge.bottom", direction: "down", distance: 0.01, when: "all", weight: 2.0}
  - task: plate_wiping
    feedback: "hold the plate 5 cm further to the left"
    pattern: amount
    amount: 0.05
    objective:
      coordination: asym_l
      rationale: "the held plate moves 5 cm left; the wiping follows it"
      terms:
        - {kind: "offset", point: "plate.center", direction: "left", distance: 0.05, when: "all", weight: 2.0}
  - task: plate_wiping
    variation: long_platter
    feedback: "it's an oblong serving tray, scrub it right to both ends"
    pattern: vocabulary
  - task: plate_wiping
    variation: big_plate
    feedback: "it's a huge dinner platter, sponge the entire surface, not just the centre"
    pattern: vocabulary
  - task: plate_wiping
    feedback: "Pulisci solo la metà sinistra del piatto, per favore."
    pattern: language
    refuse: "it"
  - task: plate_wiping
    feedback: "Wytrzyj tylko prawą połowę talerza."
    pattern: language
    refuse: "pl"
  - task: plate_wiping
    variation: faucet_above
    feedback: "watch the tap hanging over the back, and only do the front bit of the plate"
    pattern: multi_clause
  - task: plate_wiping
    variation: cup_on_plate
    feedback: "there's a mug on the left, so work around it and just clean the right side"
    pattern: multi_clause
  - task: plate_wiping
    variation: right_half
    feedback: "wipe the left half... actually no, the right half"
    pattern: multi_clause
  - task: vegetable_cutting
    feedback: "slide the carrot you're pinning down a bit further away from me on the board"
    pattern: held_object
    objective:
      coordination: asym_l
      rationale: "the held carrot moves forward; the cutting hand follows it"
      terms:
        - {kind: "offset", point: "left", direction: "forward", distance: 0.03, when: "all", weight: 2.0}
  - task: vegetable_cutting
    feedback: "shift the carrot itself over to the left a little, not the knife"
    pattern: held_object
    objective:
      coordination: asym_l
      rationale: "the held carrot moves left; the cutting hand follows it"
      terms:
        - {kind: "offset", point: "left", direction: "left", distance: 0.03, when: "all", weight: 2.0}
  - task: vegetable_cutting
    variation: near_tip
    feedback: "take your slices from the end that's on my right"
    pattern: deixis
  - task: vegetable_cutting
    variation: jar_beside
    feedback: "that little jar's in the way, move both cuts a bit to my right"
    pattern: deixis
  - task: vegetable_cutting
    variation: thin_carrot
    feedback: "don't drive the blade into the board, this carrot is skinny"
    pattern: negation
  - task: vegetable_cutting
    variation: second_carrot
    feedback: "that second carrot isn't for cutting, keep the knife off it"
    pattern: negation
  - task: vegetable_cutting
    variation: thick_slices
    feedback: "not such thin slivers please"
    pattern: negation
  - task: vegetable_cutting
    feedback: "move both cuts 2 cm toward the tip"
    pattern: amount
    amount: 0.02
    objective:
      coordination: uni_r
      rationale: "both cuts 2 cm toward the tip (-y)"
      terms:
        - {kind: "offset", point: "knife.edge", direction: "right", distance: 0.02, when: "all", weight: 2.0}
  - task: vegetable_cutting
    feedback: "cut 15 mm closer to your holding hand"
    pattern: amount
    amount: 0.015
    objective:
      coordination: uni_r
      rationale: "both cuts 1.5 cm toward the holding hand (+y)"
      terms:
        - {kind: "offset", point: "knife.edge", direction: "left", distance: 0.015, when: "all", weight: 2.0}
  - task: vegetable_cutting
    variation: thin_slices
    feedback: "I'd like skinnier rounds, more like coins"
    pattern: vocabulary
  - task: vegetable_cutting
    variation: peeler_on_board
    feedback: "the veggie peeler is right where your first chop lands, do the chops down toward the pointy end"
    pattern: vocabulary
  - task: vegetable_cutting
    variation: thick_carrot
    feedback: "the blade isn't getting all the way through, it's a chunky carrot, chop down to the chopping board"
    pattern: vocabulary
  - task: vegetable_cutting
    feedback: "Coupe des rondelles plus fines, s'il te plaît."
    pattern: language
    refuse: "fr"
  - task: vegetable_cutting
    variation: short_carrot
    feedback: "it's a stubby carrot, so keep both cuts on it and still go right through"
    pattern: multi_clause
  - task: vegetable_cutting
    variation: thin_slices
    feedback: "cut them thicker, no, sorry, I mean thinner"
    pattern: multi_clause
  - task: vegetable_cutting
    variation: jar_beside
    feedback: "mind the spice jar and make the slices chunkier while you're at it"
    pattern: multi_clause
    objective:
      coordination: uni_r
      rationale: "keep the blade off the jar and move the cuts toward the tip (thicker slices)"
      terms:
        - {kind: "keep_away", point: "knife.edge", obstacle: "jar", margin: 0.05, weight: 2.0}
        - {kind: "offset", point: "knife.edge", direction: "right", distance: 0.02, when: "end", weight: 2.0}
  - task: stir_fry
    feedback: "hold the pan up a bit higher, it's nearly resting on the hob"
    pattern: held_object
    objective:
      coordination: asym_l
      rationale: "the held pan moves up; the stirring hand follows it"
      terms:
        - {kind: "offset", point: "left", direction: "up", distance: 0.04, when: "all", weight: 2.0}
  - task: stir_fry
    feedback: "nudge the pan you're holding a touch to the right"
    pattern: held_object
    objective:
      coordination: asym_l
      rationale: "the held pan moves right; the stirring hand follows it"
      terms:
        - {kind: "offset", point: "left", direction: "right", distance: 0.03, when: "all", weight: 2.0}
  - task: stir_fry
    variation: near_side
    feedback: "stir on my side of the pan only"
    pattern: deixis
  - task: stir_fry
    feedback: "keep the spatula on the part of the pan furthest from me"
    pattern: deixis
    objective:
      coordination: uni_r
      rationale: "the same stirring, restricted to the far half"
      terms:
        - {kind: "stay_in_region", point: "spatula.tip", region: "pan.surface.far", when: "all", weight: 8.0}
        - {kind: "coverage", point: "spatula.tip", region: "pan.surface.far", radius: 0.03, height: 0.015, weight: 0.5}
  - task: stir_fry
    variation: right_side
    feedback: "don't stir the left half at all"
    pattern: negation
  - task: stir_fry
    variation: more_food
    feedback: "no scraping along the bottom, the pan's piled much higher today"
    pattern: negation
  - task: stir_fry
    variation: egg_left
    feedback: "whatever you do, don't break that egg, keep to the other side of the pan"
    pattern: negation
  - task: stir_fry
    feedback: "stir about three quarters of an inch higher"
    pattern: amount
    amount: 0.019
    objective:
      coordination: uni_r
      rationale: "the blade rides 1.9 cm higher throughout"
      terms:
        - {kind: "offset", point: "spatula.tip", direction: "up", distance: 0.019, when: "all", weight: 2.0}
  - task: stir_fry
    feedback: "shift the stirring 20 mm furhter from me"
    pattern: amount
    amount: 0.02
    objective:
      coordination: uni_r
      rationale: "the stirring moves 2 cm forward"
      terms:
        - {kind: "offset", point: "spatula.tip", direction: "forward", distance: 0.02, when: "all", weight: 2.0}
  - task: stir_fry
    variation: big_pan
    feedback: "it's a huge skillet, sweep the spatula round the whole thing"
    pattern: vocabulary
  - task: stir_fry
    variation: tongs_right
    feedback: "there are tongs lying across the right-hand bit, could you keep your tossing to the left?"
    pattern: vocabulary
  - task: stir_fry
    feedback: "フライパンの左側だけを混ぜてください。"
    pattern: language
    refuse: "ja"
  - task: stir_fry
    feedback: "Mexe só do lado direito da frigideira, por favor."
    pattern: language
    refuse: "pt"
  - task: stir_fry
    variation: lid_far
    feedback: "there's a lid propped over the back, so stay near the front and don't bump it"
    pattern: multi_clause
  - task: stir_fry
    variation: small_pan
    feedback: "this pan's tiny, so tighter circles and keep inside the rim"
    pattern: multi_clause
  - task: stir_fry
    variation: right_side
    feedback: "stir the left side, wait, no, the right side"
    pattern: multi_clause
  - task: steak_flip
    feedback: "hold the pan a bit lower while you flip"
    pattern: held_object
    objective:
      coordination: asym_l
      rationale: "the held pan moves down; the flipping hand follows it"
      terms:
        - {kind: "offset", point: "left", direction: "down", distance: 0.03, when: "all", weight: 2.0}
  - task: steak_flip
    feedback: "shift the pan a little to the left before flipping"
    pattern: held_object
    objective:
      coordination: asym_l
      rationale: "the held pan moves left; the flipping hand follows it"
      terms:
        - {kind: "offset", point: "left", direction: "left", distance: 0.03, when: "all", weight: 2.0}
  - task: steak_flip
    variation: near_side
    feedback: "I want it to come down on my side of the pan"
    pattern: deixis
  - task: steak_flip
    variation: left_side
    feedback: "flip it onto the left half, as I see it from here"
    pattern: deixis
  - task: steak_flip
    variation: keep_low
    feedback: "no need to lift it up that high"
    pattern: negation
  - task: steak_flip
    variation: sauce_spot
    feedback: "don't drop it in the sauce puddle, go left of it"
    pattern: negation
  - task: steak_flip
    variation: right_side
    feedback: "not on the left, the right side is hotter"
    pattern: negation
  - task: steak_flip
    feedback: "flip it two inches further to the right"
    pattern: amount
    amount: 0.0508
    objective:
      coordination: uni_r
      rationale: "the flip moves 5.08 cm to the right"
      terms:
        - {kind: "offset", point: "right", direction: "right", distance: 0.0508, when: "all", weight: 2.0}
  - task: steak_flip
    variation: small_pan
    feedback: "it's landing on the rim, start the flip about 3 cm closer to me"
    pattern: amount
    amount: 0.03
  - task: steak_flip
    variation: thick_steak
    feedback: "this is a thick ribeye, raise the turner higher so it has room to roll over"
    pattern: vocabulary
  - task: steak_flip
    variation: hood_above
    feedback: "mind the extractor fan overhead, keep the flipper below it"
    pattern: vocabulary
  - task: steak_flip
    feedback: "Draai de biefstuk om naar de linkerkant van de pan."
    pattern: language
    refuse: "nl"
  - task: steak_flip
    feedback: "请把牛排翻到锅的右边。"
    pattern: language
    refuse: "zh-cn"
  - task: steak_flip
    variation: shaker_in_pan
    feedback: "there's a salt shaker out at the far side, so flip it closer to me and keep clear of it"
    pattern: multi_clause
  - task: steak_flip
    variation: hood_above
    feedback: "stay under the hood and land it on the left half"
    pattern: multi_clause
    objective:
      coordination: uni_r
      rationale: "keep below the hood and flip over the left half"
      terms:
        - {kind: "keep_away", point: "spatula.center", obstacle: "hood", margin: 0.06, weight: 2.0}
        - {kind: "offset", point: "right", direction: "left", distance: 0.045, when: "all", weight: 2.0}
  - task: steak_flip
    variation: left_side
    feedback: "flip it to the right, hang on, no, to the left"
    pattern: multi_clause
