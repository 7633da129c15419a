version: 1
# Held-out people feedback, round 11. Written blind: without reading the offline reasoner, its
# prompts or data, the tests or the docs; only the tasks' variation files, task layouts, the scene
# and the Objective schema were read. To be scored once.
#
# Conventions:
# - world frame x forward, y left, z up (metres);
# - the person stands behind the robot at -x and faces the same way: "toward me" / "nearer me" /
#   "my side" = backward (-x), "away from me" / "far side" = forward (+x); the person's left and
#   right are the robot's left and right;
# - an item with `variation` and no `objective` is scored against that variation's annotated
#   objective, exactly; own golds keep only the terms the words demand;
# - `amount` is the distance (m) the person stated, along the gold's offset direction(s);
# - words used one way by a task's own annotations follow that task (pot_place: "further back" on a
#   burner = forward; steak_flip: flipping "closer / nearer me" = backward; bowl_shelve: the shelf's
#   "front" = backward); elsewhere "back" is avoided;
# - in plate_wiping, vegetable_cutting, stir_fry and steak_flip the left hand holds the object and the
#   right works with the tool: a change of the tool's motion is uni_r, moving the held object is asym_l
#   with an offset of plate.center (plate_wiping) or `left` (the others);
# - `refuse`: a request in another language (ISO code); the right answer is a one-line refusal naming it.
items:
  # ---------------------------------------------------------------- bowl_shelve
  - task: bowl_shelve
    variation: tall_bowl
    feedback: "Heads up, this bowl is a lot deeper than the usual one, so its base hangs low and you'll grind it into the board."
    pattern: held_object
  - task: bowl_shelve
    variation: short_bowl
    feedback: "That shallow one clattered down, you opened your grip while it was still floating above the shlef."
    pattern: held_object
  - task: bowl_shelve
    variation: ladle_in_bowl
    feedback: "With the ladle standing up in it there's no headroom under the board above, so it'll have to go up top."
    pattern: held_object
  - task: bowl_shelve
    variation: right_side
    feedback: "Over on my right, please, that end of the shelf is where the bowls live."
    pattern: deixis
  - task: bowl_shelve
    feedback: "Leave it closer to me, right by the front lip of the shelf."
    pattern: deixis
    objective:
      coordination: sym
      rationale: the same board, the bowl set down nearer the person (toward the shelf's front edge)
      terms:
        - {kind: offset, point: bowl.center, direction: backward, distance: 0.04, weight: 2.0}
  - task: bowl_shelve
    variation: top_shelf
    feedback: "Anywhere but the bottom board, I can never reach down there."
    pattern: negation
  - task: bowl_shelve
    variation: lamp_above
    feedback: "Don't swing it up so high, that pendant light is hanging right over your path."
    pattern: negation
  - task: bowl_shelve
    variation: cup_on_shelf
    feedback: "Not all the way in, there's a mug sitting at the back and you'll bump it."
    pattern: negation
  - task: bowl_shelve
    feedback: "Can you set it down three inches further right than that?"
    pattern: amount
    amount: 0.076
    objective:
      coordination: sym
      rationale: the same board, 3 in (7.6 cm) to the right
      terms:
        - {kind: offset, point: bowl.center, direction: right, distance: 0.076, weight: 2.0}
  - task: bowl_shelve
    feedback: "nudge it left by 60 mm or so"
    pattern: amount
    amount: 0.06
    objective:
      coordination: sym
      rationale: the same board, 6 cm to the left
      terms:
        - {kind: offset, point: bowl.center, direction: left, distance: 0.06, weight: 2.0}
  - task: bowl_shelve
    variation: vase_in_path
    feedback: "theres a vaze of flowers on the bench, hop the bowl up and over it"
    pattern: vocabulary
  - task: bowl_shelve
    variation: top_shelf
    feedback: "Top tier of the rack, ta."
    pattern: vocabulary
  - task: bowl_shelve
    feedback: "Lift it higher as you go and leave it on the right end of the shelf."
    pattern: multi_clause
    objective:
      coordination: sym
      rationale: a higher carrying arc, and the right part of the lower board
      terms:
        - {kind: pass_above, point: bowl.center, height: 0.27, weight: 2.0}
        - {kind: reach, point: bowl.center, target: shelf.lower.right, when: end}
  - task: bowl_shelve
    variation: right_side
    feedback: "Put it at the left end, sorry, no, I mean the right end."
    pattern: multi_clause
  - task: bowl_shelve
    variation: lamp_above
    feedback: "Keep it down low under that lamp, and set the bowl at the left end of the shelf."
    pattern: multi_clause
    objective:
      coordination: sym
      rationale: the rim stays under the lamp; the bowl ends on the left part of the lower board
      terms:
        - {kind: keep_away, point: bowl.rim, obstacle: lamp, margin: 0.03, weight: 2.0}
        - {kind: reach, point: bowl.center, target: shelf.lower.left, when: end}
  - task: bowl_shelve
    feedback: "Stell die Schüssel bitte auf das obere Regalbrett."
    pattern: language
    refuse: de

  # ---------------------------------------------------------------- pot_place
  - task: pot_place
    variation: tall_pot
    feedback: "That's the big stockpot, its base sits way lower than the usual pot, so stop sooner."
    pattern: held_object
  - task: pot_place
    variation: full_pot
    feedback: "It's brimming with broth, no need to hoist it up like that."
    pattern: held_object
  - task: pot_place
    variation: short_pot
    feedback: "This little saucepan is shallow, you keep letting go while it's still hovering over the ring."
    pattern: held_object
  - task: pot_place
    variation: right_burner
    feedback: "The burner on my right."
    pattern: deixis
  - task: pot_place
    variation: back_of_burner
    feedback: "Set it a touch further away from where I'm standing."
    pattern: deixis
  - task: pot_place
    feedback: "Bring it more toward me on that burner, I can barely reach the handles."
    pattern: deixis
    objective:
      coordination: sym
      rationale: the same burner, the pot set down nearer the person
      terms:
        - {kind: offset, point: pot.center, direction: backward, distance: 0.04, weight: 2.0}
  - task: pot_place
    variation: pan_on_burner
    feedback: "Not on that one, there's already a frying pan sitting there."
    pattern: negation
  - task: pot_place
    variation: range_hood
    feedback: "No big arc this time, that hood hangs really low."
    pattern: negation
  - task: pot_place
    feedback: "About two inches further from me, please."
    pattern: amount
    amount: 0.05
    objective:
      coordination: sym
      rationale: the same burner, 5 cm further from the person
      terms:
        - {kind: offset, point: pot.center, direction: forward, distance: 0.05, weight: 2.0}
  - task: pot_place
    feedback: "Shift it over to the right by a few centimetres, say three."
    pattern: amount
    amount: 0.03
    objective:
      coordination: sym
      rationale: the same burner, the pot 3 cm to the right
      terms:
        - {kind: offset, point: pot.center, direction: right, distance: 0.03, weight: 2.0}
  - task: pot_place
    variation: right_burner
    feedback: "Stick it on the right-hand ring of the hob, cheers."
    pattern: vocabulary
  - task: pot_place
    variation: kettle_in_path
    feedback: "Watch the jug kettle, take the pot up and over it."
    pattern: vocabulary
  - task: pot_place
    feedback: "Pon la olla en el fuego de la derecha, por favor."
    pattern: language
    refuse: es
  - task: pot_place
    feedback: "Solleva di più la pentola mentre la porti."
    pattern: language
    refuse: it
  - task: pot_place
    variation: kettle_in_path
    feedback: "Get over the kettle first and then put it on the right burnr instead."
    pattern: multi_clause
    objective:
      coordination: sym
      rationale: pass above the kettle, and the right burner
      terms:
        - {kind: pass_above, point: pot.bottom, obstacle: kettle, margin: 0.03, weight: 2.0}
        - {kind: reach, point: pot.center, target: burner.right.space, when: end}
  - task: pot_place
    variation: pan_on_burner
    feedback: "The left one's got a pan on it, so use the right, and keep it low, the soup's full to the top."
    pattern: multi_clause
    objective:
      coordination: sym
      rationale: the free right burner, clear of the pan, on a low carrying path
      terms:
        - {kind: reach, point: pot.center, target: burner.right.space, when: end, weight: 2.0}
        - {kind: keep_away, point: pot.bottom, obstacle: pan, margin: 0.03}
        - {kind: stay_in_region, point: pot.center, region: low_band}

  # ---------------------------------------------------------------- plate_wiping
  - task: plate_wiping
    variation: big_plate
    feedback: "That's a big serving plate and you've only done the middle of it."
    pattern: held_object
  - task: plate_wiping
    feedback: "You're holding the plate way too low, bring it up a bit while you scrub."
    pattern: held_object
    objective:
      coordination: asym_l
      rationale: the left hand holds the plate higher; the sponge follows in its frame
      terms:
        - {kind: offset, point: plate.center, direction: up, distance: 0.05, when: all, weight: 2.0}
  - task: plate_wiping
    variation: small_plate
    feedback: "It's only a saucer in your hand this time, the sponge keeps sliding off it."
    pattern: held_object
  - task: plate_wiping
    variation: far_half
    feedback: "Just the side furthest from me."
    pattern: deixis
  - task: plate_wiping
    feedback: "Only do the half nearest me."
    pattern: deixis
    objective:
      coordination: uni_r
      rationale: the same wiping, restricted to the near half
      terms:
        - {kind: stay_in_region, point: sponge.bottom, region: plate.surface.near, when: all, weight: 2.0}
        - {kind: coverage, point: sponge.bottom, region: plate.surface.near, radius: 0.03, height: 0.015, weight: 2.0}
  - task: plate_wiping
    feedback: "Hold the plaet nearer to me while you wipe, so I can see it."
    pattern: deixis
    objective:
      coordination: asym_l
      rationale: the left hand brings the plate toward the person; the sponge follows
      terms:
        - {kind: offset, point: plate.center, direction: backward, distance: 0.05, when: all, weight: 2.0}
  - task: plate_wiping
    variation: knife_on_plate
    feedback: "Stay clear of the knife on the right; the rest still needs doing."
    pattern: negation
  - task: plate_wiping
    variation: left_half
    feedback: "Don't bother with the right half."
    pattern: negation
  - task: plate_wiping
    feedback: "Could you hold the plate 2 cm more to the left while you clean it?"
    pattern: amount
    amount: 0.02
    objective:
      coordination: asym_l
      rationale: the left hand holds the plate 2 cm further left; the sponge follows
      terms:
        - {kind: offset, point: plate.center, direction: left, distance: 0.02, when: all, weight: 2.0}
  - task: plate_wiping
    feedback: "Hold the dish roughly an inch and a half further away from me."
    pattern: amount
    amount: 0.038
    objective:
      coordination: asym_l
      rationale: the left hand holds the plate 3.8 cm further from the person; the sponge follows
      terms:
        - {kind: offset, point: plate.center, direction: forward, distance: 0.038, when: all, weight: 2.0}
  - task: plate_wiping
    variation: faucet_above
    feedback: "Careful of the mixer tap overhead, just scrub the front bit of the plate."
    pattern: vocabulary
  - task: plate_wiping
    variation: long_platter
    feedback: "It's a long serving tray, give it a scrub from tip to tip."
    pattern: vocabulary
  - task: plate_wiping
    feedback: "Essuie seulement la moitié gauche de l'assiette."
    pattern: language
    refuse: fr
  - task: plate_wiping
    feedback: "Limpa o prato inteiro, ainda está sujo."
    pattern: language
    refuse: pt
  - task: plate_wiping
    feedback: "Do the left half only, and hold the plate up a bit higher for me."
    pattern: multi_clause
    objective:
      coordination: asym_l
      rationale: the plate held higher (the sponge following it), wiping only its left half
      terms:
        - {kind: offset, point: plate.center, direction: up, distance: 0.05, when: all, weight: 2.0}
        - {kind: stay_in_region, point: sponge.bottom, region: plate.surface.left, when: all, weight: 2.0}
  - task: plate_wiping
    variation: right_half
    feedback: "Wipe the left half, no, hang on, make that the right half."
    pattern: multi_clause

  # ---------------------------------------------------------------- vegetable_cutting
  - task: vegetable_cutting
    variation: thick_carrot
    feedback: "This carrot's a chunky one, the slices are still hanging on at the bottom."
    pattern: held_object
  - task: vegetable_cutting
    variation: short_carrot
    feedback: "It's a stubby little carot you're holding, so your second cut is just slicing air."
    pattern: held_object
  - task: vegetable_cutting
    variation: near_tip
    feedback: "Take the slices from the end on my right."
    pattern: deixis
  - task: vegetable_cutting
    variation: second_carrot
    feedback: "There's a spare carrot lying just beyond this one, away from me, so keep the blade on my side of it."
    pattern: deixis
  - task: vegetable_cutting
    feedback: "Cut a bit further to my left, closer to where you're gripping."
    pattern: deixis
    objective:
      coordination: uni_r
      rationale: both cuts moved toward the holding hand (+y)
      terms:
        - {kind: offset, point: knife.edge, direction: left, distance: 0.02, when: all, weight: 2.0}
  - task: vegetable_cutting
    variation: thin_carrot
    feedback: "Don't go through into the board, this one's skinny."
    pattern: negation
  - task: vegetable_cutting
    variation: peeler_on_board
    feedback: "Not on top of the peeler! Do your cuts further toward the tip."
    pattern: negation
  - task: vegetable_cutting
    variation: thick_slices
    feedback: "No more paper-thin rounds, I'd like them chunkier."
    pattern: negation
  - task: vegetable_cutting
    feedback: "Pull the carrot about 4 cm toward me before you slice."
    pattern: amount
    amount: 0.04
    objective:
      coordination: asym_l
      rationale: the holding hand moves the carrot 4 cm toward the person; the knife follows
      terms:
        - {kind: offset, point: left, direction: backward, distance: 0.04, when: all, weight: 2.0}
  - task: vegetable_cutting
    feedback: "Move both cuts 2 cm toward the tip."
    pattern: amount
    amount: 0.02
    objective:
      coordination: uni_r
      rationale: both cuts 2 cm toward the tip (-y)
      terms:
        - {kind: offset, point: knife.edge, direction: right, distance: 0.02, when: all, weight: 2.0}
  - task: vegetable_cutting
    variation: thin_slices
    feedback: "Could you do them wafer-thin, like little coins?"
    pattern: vocabulary
  - task: vegetable_cutting
    variation: jar_beside
    feedback: "Watch the little spice pot by your first chop and do the slicing further down toward the point."
    pattern: vocabulary
  - task: vegetable_cutting
    variation: thin_carrot
    feedback: "Ease off, you're gouging the chopping board."
    pattern: vocabulary
  - task: vegetable_cutting
    feedback: "Snijd de wortel in dunnere plakjes, alsjeblieft."
    pattern: language
    refuse: nl
  - task: vegetable_cutting
    variation: jar_beside
    feedback: "Keep clear of that jar and make the pieces a bit thicker."
    pattern: multi_clause
    objective:
      coordination: uni_r
      rationale: the blade kept off the jar, the cuts moved toward the tip and further apart
      terms:
        - {kind: keep_away, point: knife.edge, obstacle: jar, margin: 0.05, weight: 2.0}
        - {kind: offset, point: knife.edge, direction: right, distance: 0.02}
  - task: vegetable_cutting
    variation: near_tip
    feedback: "Cut nearer your hand, no wait, the other end, by the tip."
    pattern: multi_clause

  # ---------------------------------------------------------------- stir_fry
  - task: stir_fry
    variation: big_pan
    feedback: "I've handed you the big wok this time and you're only getting the middle."
    pattern: held_object
  - task: stir_fry
    variation: more_food
    feedback: "The pan's piled up with veg now, you're ploughing right into it."
    pattern: held_object
  - task: stir_fry
    variation: near_side
    feedback: "Stir on my side of the pan."
    pattern: deixis
  - task: stir_fry
    feedback: "Work the half of the pan that's away from me."
    pattern: deixis
    objective:
      coordination: uni_r
      rationale: the same stirring, restricted to the far half
      terms:
        - {kind: stay_in_region, point: spatula.tip, region: pan.surface.far, when: all, weight: 8.0}
        - {kind: coverage, point: spatula.tip, region: pan.surface.far, radius: 0.03, height: 0.015, weight: 0.5}
  - task: stir_fry
    variation: left_side
    feedback: "Keep to my left in the pan."
    pattern: deixis
  - task: stir_fry
    variation: egg_left
    feedback: "The egg's on the left, don't you dare break it."
    pattern: negation
  - task: stir_fry
    variation: tongs_right
    feedback: "Keep off the right side where the tongs are."
    pattern: negation
  - task: stir_fry
    feedback: "Hold the pan about 5 cm higher."
    pattern: amount
    amount: 0.05
    objective:
      coordination: asym_l
      rationale: the holding hand raises the pan 5 cm; the spatula follows in its frame
      terms:
        - {kind: offset, point: left, direction: up, distance: 0.05, when: all, weight: 2.0}
  - task: stir_fry
    feedback: "Lift the spatual roughly an inch, it's scraping."
    pattern: amount
    amount: 0.025
    objective:
      coordination: uni_r
      rationale: the blade rides 2.5 cm higher
      terms:
        - {kind: offset, point: spatula.tip, direction: up, distance: 0.025, when: all, weight: 2.0}
  - task: stir_fry
    variation: lid_far
    feedback: "The lid's propped against the back of the skillet, stick to the front."
    pattern: vocabulary
  - task: stir_fry
    variation: right_side
    feedback: "Just stir the right-hand side of the wok, cheers."
    pattern: vocabulary
  - task: stir_fry
    feedback: "フライパンの右側だけを混ぜてください。"
    pattern: language
    refuse: ja
  - task: stir_fry
    feedback: "Rör bara i vänstra halvan av pannan."
    pattern: language
    refuse: sv
  - task: stir_fry
    feedback: "Stir higher up and keep to the right side."
    pattern: multi_clause
    objective:
      coordination: uni_r
      rationale: the blade higher over the food, on the right side of the pan
      terms:
        - {kind: offset, point: spatula.tip, direction: up, distance: 0.02, when: all, weight: 2.0}
        - {kind: stay_in_region, point: spatula.tip, region: pan.surface.right, when: all, weight: 2.0}
  - task: stir_fry
    variation: near_side
    feedback: "Stir the far half, actually no, the half by me."
    pattern: multi_clause
  - task: stir_fry
    variation: big_pan
    feedback: "Don't dig into the food so much, and make bigger circles, it's a wide pan."
    pattern: multi_clause
    objective:
      coordination: uni_r
      rationale: wider circles over the whole pan, the blade riding higher
      terms:
        - {kind: coverage, point: spatula.tip, region: pan.surface, radius: 0.03, height: 0.015, weight: 3.0}
        - {kind: offset, point: spatula.tip, direction: up, distance: 0.015, when: all}

  # ---------------------------------------------------------------- steak_flip
  - task: steak_flip
    variation: thick_steak
    feedback: "That's a thick ribeye, it needs more air under it to turn over."
    pattern: held_object
  - task: steak_flip
    variation: big_steak
    feedback: "It's a long slab of meat and it keeps landing by the far rim."
    pattern: held_object
  - task: steak_flip
    variation: small_pan
    feedback: "You've got the little pan today, the steak's ending up half off it."
    pattern: held_object
  - task: steak_flip
    variation: near_side
    feedback: "Land it on the half nearest me."
    pattern: deixis
  - task: steak_flip
    feedback: "Flip it onto the far side, away from me."
    pattern: deixis
    objective:
      coordination: uni_r
      rationale: flip from further forward, so the steak lands on the far half
      terms:
        - {kind: offset, point: right, direction: forward, distance: 0.03, when: all, weight: 2.0}
  - task: steak_flip
    variation: right_side
    feedback: "Turn it onto my right-hand side of the pan."
    pattern: deixis
  - task: steak_flip
    variation: keep_low
    feedback: "No need to heave the spatula up so high."
    pattern: negation
  - task: steak_flip
    variation: sauce_spot
    feedback: "Not into that puddle of sauce, to the left of it."
    pattern: negation
  - task: steak_flip
    feedback: "Flip it fifty millimetres further left."
    pattern: amount
    amount: 0.05
    objective:
      coordination: uni_r
      rationale: flip from 5 cm further left
      terms:
        - {kind: offset, point: right, direction: left, distance: 0.05, when: all, weight: 2.0}
  - task: steak_flip
    feedback: "Hold the pan 3 cm lower."
    pattern: amount
    amount: 0.03
    objective:
      coordination: asym_l
      rationale: the holding hand lowers the pan 3 cm; the spatula follows in its frame
      terms:
        - {kind: offset, point: left, direction: down, distance: 0.03, when: all, weight: 2.0}
  - task: steak_flip
    variation: hood_above
    feedback: "Watch the cooker hood, keep the fish slice down low."
    pattern: vocabulary
  - task: steak_flip
    variation: shaker_in_pan
    feedback: "Mind the salt cellar, flip it short of it, nearer to me."
    pattern: vocabulary
  - task: steak_flip
    feedback: "스테이크를 팬 왼쪽으로 뒤집어 주세요."
    pattern: language
    refuse: ko
  - task: steak_flip
    feedback: "Nie podnoś łopatki tak wysoko."
    pattern: language
    refuse: pl
  - task: steak_flip
    feedback: "Flip it lower and more to the right."
    pattern: multi_clause
    objective:
      coordination: uni_r
      rationale: the blade kept low over the pan, the flip moved right
      terms:
        - {kind: stay_in_region, point: spatula.center, region: pan.low, when: all, weight: 2.0}
        - {kind: offset, point: right, direction: right, distance: 0.045, when: all}
  - task: steak_flip
    variation: hood_above
    feedback: "Keep under the hood and land it a bit closer to me."
    pattern: multi_clause
    objective:
      coordination: uni_r
      rationale: stay below the hood; flip from further back (toward the person)
      terms:
        - {kind: keep_away, point: spatula.center, obstacle: hood, margin: 0.06, weight: 2.0}
        - {kind: offset, point: right, direction: backward, distance: 0.04, when: all}
