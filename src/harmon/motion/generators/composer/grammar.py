"""Words that connect or frame actions: clause connectors, negations, passive voice, stop words, filler."""

from __future__ import annotations

# connectors between clauses
SEQUENCE_WORDS = frozenset(
    (
        "then afterwards afterward later finally lastly eventually subsequently next before until till "
        "thereafter followed"
    ).split()
)
SIMULTANEOUS_WORDS = frozenset("while whilst meanwhile simultaneously during as whereas".split())
NEGATIONS = frozenset({"not", "without", "never", "no", "nor"})

STOPWORDS = frozenset(
    (
        "a an the this that these those his her its their my your our him them it he she they person man "
        "woman human someone somebody robot humanoid subject figure guy individual people character actor boy "
        "girl lady gentleman child kid player dancer athlete boxer soldier fighter runner walker jumper body "
        "is are was were be been being am does did do doing has have had having get receive will would can "
        "could should may might must shall to of in on at with by for from into onto over under and or but so "
        "then some any which who whom what where there here himself herself itself themselves oneself one "
        "also just very really again still like if though although because slightly bit begin begins start "
        "starts starting started try tries trying attempt seem seems appear appears make makes making made "
        "perform performs performing performed give gives execute executes motion motions movement movements "
        "gesture gestures action actions way manner fashion style position posture pose kind sort type "
        "sequence series something thing object while as when after about around towards toward through "
        "across along off out within between against upon than too same other another each every all both few "
        "several many more most much such own stop until first second now once ready quite rather somewhat "
        "almost nearly approximately roughly about continue continues keep keeps going use uses using simple "
        "basic normal original himself air place spot way time moment while further forth front behind"
    ).split()
)
FILLER = frozenset(
    (
        "motion movement gesture action something object thing item stuff way manner pose position posture "
        "series sequence kind sort type bit part area room floor ground table desk chair wall window ball box "
        "start starting end direction speed pace distance path line track route location spot place front "
        "side back support help activity exercise routine shape pattern number couple while again once moment "
        "instance time amount level height size length axis origin point music song rhythm beat lot body "
        "upper lower whole entire full sudden hand arm leg foot feet head obstacle step original initial "
        "previous same take away play single successive complete radius together extended compensate need "
        "pass hold touch draw target track air there short again hat wear interact interaction complex repeat "
        "repeats mimic imitate pretend show display try attempt diameter width"
    ).split()
)

# passive voice: "is pushed", "gets shoved", "receives a push"
PASSIVE_MARKERS = frozenset(
    {"be", "is", "are", "was", "were", "been", "being", "get", "gets", "got", "getting", "receive"}
)
PASSIVE_FORMS = frozenset(
    {"pushed", "shoved", "bumped", "knocked", "nudged", "jostled", "perturbed", "disturbed", "struck"}
)
RECEIVING = frozenset({"receive", "get", "take", "feel"})  # "receives a push": the action is suffered
AGAIN_WORDS = frozenset({"again", "repeat", "repeatedly"})  # a clause that repeats the one before
DETERMINERS = frozenset({"the", "his", "her", "its", "their", "a"})
ARTICLES = frozenset({"a", "the"})
