"""How words are written: irregular forms, common misspellings, multi-word phrases and number words.

The tables are written as ``form:lemma`` pairs (and ``phrase > joined`` for phrases) to stay readable.
"""

from __future__ import annotations


def _pairs(text: str) -> dict[str, str]:
    return dict(pair.split(":") for pair in text.split())


def _phrases(text: str) -> list[tuple[str, str]]:
    return [(a.strip(), b.strip()) for a, b in (part.split(">") for part in text.split(";") if part.strip())]


# inflected forms the suffix rules of ``text.lemmatize`` would get wrong (or that are common enough to list)
IRREGULAR: dict[str, str] = _pairs(
    "ran:run running:run runs:run threw:throw thrown:throw stood:stand took:take taken:take bent:bend "
    "knelt:kneel kneeled:kneel sat:sit sitting:sit made:make gave:give given:give shook:shake shaken:shake "
    "held:hold swung:swing spun:spin spinning:spin went:go gone:go goes:go came:come did:do does:do done:do "
    "got:get gotten:get getting:get fell:fall fallen:fall leapt:leap leaped:leap caught:catch struck:strike "
    "hit:hit hitting:hit put:put putting:put feet:foot stepped:step stepping:step hopped:hop hopping:hop "
    "jogged:jog jogging:jog clapped:clap clapping:clap dropped:drop dropping:drop stopped:stop stopping:stop "
    "flapped:flap flapping:flap slipped:slip tripped:trip tripping:trip skipped:skip skipping:skip nodded:nod "
    "nodding:nod grabbed:grab grabbing:grab hugged:hug hugging:hug patted:pat patting:pat squatted:squat "
    "squatting:squat swimming:swim swam:swim sprinted:sprint rubbing:rub rubbed:rub stirred:stir "
    "stirring:stir dancing:dance lying:lie lay:lie waving:wave raising:raise raises:raise raised:raise "
    "wiping:wipe taking:take making:make doing:do leaves:leave left:left people:person men:man women:woman "
    "knees:knee steps:step arms:arm hands:hand legs:leg began:begin begun:begin brought:bring flew:fly "
    "flown:fly sunk:sink sank:sink bit:bit slid:slide hid:hide swept:sweep rode:ride led:lead shot:shoot "
    "spread:spread cut:cut set:set lost:lose kept:keep felt:feel crept:creep wound:wind rose:rise risen:rise "
    "arose:arise ate:eat eaten:eat drank:drink drunk:drunk thumbs:thumb fists:fist fingers:finger "
    "waltzes:waltz lunges:lunge lunging:lunge boxing:boxing fencing:fencing circling:circling waves:wave "
    "pushed:push pushing:push shoved:shove circles:circle curves:curve degrees:degree seconds:second "
    "meters:meter metres:metre times:time jumps:jump squats:squat kicks:kick claps:clap punches:punch "
    "crosses:cross touches:touch reaches:reach stretches:stretch catches:catch wipes:wipe dances:dance "
    "poses:pose rises:rise hops:hop bows:bow nods:nod looks:look turns:turn walks:walk sways:sway "
)
TYPOS: dict[str, str] = {
    **_pairs(
        "wals:walks walkes:walks wakling:walking walkign:walking wlaks:walks trun:turn foreward:forward "
        "forwards:forward fowards:forward foward:forward quater:quarter squad:squat squads:squats "
        "sqatted:squatted sqaut:squat cirle:circle cricle:circle rigth:right rihgt:right sholder:shoulder "
        "degress:degrees perfoms:performs preforms:performs joggs:jogs wawing:waving bendig:bending beeing:being "
        "counte:counter conterclockwise:counterclockwise contercounterclockwise:counterclockwise "
        "counterclock:counterclockwise anticlock:counterclockwise strid:stride litlle:little continiues:continues "
        "subect:subject somesone:someone persond:person peron:person thean:then hight:height spining:spinning "
        "ist:is tu:to denn:then backwords:backwards bakwards:backwards bak:back okay:ok hes:he shes:she "
        "theyre:they thier:their teh:the adn:and wiht:with lef:left leftside:left rightside:right rightt:right "
        "handed:hand armed:arm footed:foot "
    ),
    "lefthand": "left hand",
    "righthand": "right hand",
}

# multi-word phrases joined into one token before matching (order matters: longer first)
PHRASES: list[tuple[str, str]] = _phrases(
    "counter clockwise > counterclockwise; anti clockwise > counterclockwise; counter clock wise > "
    "counterclockwise; clock wise > clockwise; figure of eight > figure_eight; figure eight > figure_eight; "
    "figure of 8 > figure_eight; figure 8 > figure_eight; zig zag > zigzag; zig zagging > zigzag; starting "
    "point > start_point; starting position > start_point; start position > start_point; starting place > "
    "start_point; starting spot > start_point; starting line > start_point; start point > start_point; "
    "original position > start_point; original spot > start_point; original place > start_point; where he "
    "started > start_point; where she started > start_point; where they started > start_point; where it "
    "started > start_point; where he began > start_point; where she began > start_point; where they began > "
    "start_point; to the start > to start_point; back to start > back to start_point; to the beginning > to "
    "start_point; back and forth > back_and_forth; forth and back > "
    "back_and_forth; to and fro > back_and_forth; forward and backward > back_and_forth; forwards and "
    "backwards > back_and_forth; backward and forward > back_and_forth; backwards and forwards > "
    "back_and_forth; left and right > left_and_right; right and left > left_and_right; side to side > "
    "side_to_side; up and down > up_and_down; down and up > up_and_down; one after another > alternately; one "
    "after the other > alternately; again and again > repeatedly; over and over > repeatedly; all fours > "
    "all_fours; thumbs up > thumbs_up; thumb up > thumbs_up; thumbs down > thumbs_down; thumb down > "
    "thumbs_down; peace sign > v_sign; victory sign > v_sign; v sign > v_sign; peace gesture > v_sign; ok "
    "sign > ok_sign; ok gesture > ok_sign; okay sign > ok_sign; ok symbol > ok_sign; high five > high_five; "
    "jumping jacks > jumping_jack; jumping jack > jumping_jack; jumping jax > jumping_jack; star jump > "
    "jumping_jack; star jumps > jumping_jack; t pose > t_pose; about face > about_face; tip toe > tip_toe; "
    "tip toes > tip_toe; one legged > one_legged; on the spot > on spot; pick up > pick_up; picks up > "
    "pick_up; picked up > pick_up; picking up > pick_up; put down > put_down; puts down > put_down; putting "
    "down > put_down; sets down > put_down; stand up > stand_up; stands up > stand_up; standing up > "
    "stand_up; stood up > stand_up; gets up > stand_up; get up > stand_up; getting up > stand_up; got up > "
    "stand_up; upper body > upper_body; reach out > reach_out; reaches out > reach_out; after that > then; "
    "after this > then; after which > then; and then > then; at the same time > simultaneously; in the "
    "meantime > meanwhile; at once > simultaneously; followed by > then; as if > like; as though > like; such "
    "as > like; as well > also; a couple of > 2; a couple > 2; a few > 3; a pair of > 2; multiple > 3; "
    "several > 3; a lot of > 3; some more steps > 3 steps; some steps > 3 steps; some meters > 3 meters; some "
    "metres > 3 meters; few steps > 3 steps; a step > 1 step; a stride > 1 stride; step up > step_up; hook "
    "punch > hook_punch; twist dance > twist_dance; dance like > dance; cha cha cha > cha; cha cha > cha "
)
NUMBER_WORDS: dict[str, float] = {
    word: float(value)
    for word, value in _pairs(
        "zero:0 one:1 two:2 three:3 four:4 five:5 six:6 seven:7 eight:8 nine:9 ten:10 eleven:11 twelve:12 "
        "thirteen:13 fourteen:14 fifteen:15 sixteen:16 seventeen:17 eighteen:18 nineteen:19 twenty:20 thirty:30 "
        "forty:40 fifty:50 sixty:60 seventy:70 eighty:80 ninety:90 hundred:100 "
    ).items()
}
COUNT_WORDS = {"once": 1, "twice": 2, "thrice": 3, "repeatedly": 3, "several": 3, "triple": 3, "double": 2}
