"""Library text retrieval: term normalisation and BM25 ranking."""

from __future__ import annotations

import pytest

from harmon.motion.generators.bm25 import Bm25Index, analyse, stem, terms


@pytest.mark.parametrize(
    ("words", "stem_"),
    [
        (("wave", "waves", "waving", "waved"), "wav"),
        (("hand", "hands"), "hand"),
        (("run", "running", "runs"), "run"),
        (("punch", "punches", "punching"), "punch"),
        (("bow", "bowing", "bows"), "bow"),
        (("step", "stepping", "stepped"), "step"),
    ],
)
def test_stems_fold_plurals_and_verb_forms(words, stem_):
    assert {stem(w) for w in words} == {stem_}


def test_stop_words_and_synonyms():
    assert terms("A man waves goodbye with his right arm") == ["wav", "wav", "right", "hand"]
    assert terms("the robot walks backwards") == ["walk", "back"]
    assert analyse("bow politely") == [("bow", "bow"), ("politely", "polit")]
    assert terms("") == []


def test_bm25_prefers_more_and_rarer_matching_terms():
    labels = ["wave right hand", "wave left hand", "raise up right hand", "bow", "walk", "walk back"]
    index = Bm25Index.from_texts(labels)
    scores = index.scores(terms("wave with the right hand"))
    assert max(range(len(labels)), key=scores.__getitem__) == 0
    assert scores[0] > scores[1] > 0 and scores[0] > scores[2] > 0
    assert scores[3] == 0.0 and scores[4] == 0.0
    back = index.scores(terms("walking backward"))
    assert back[5] > back[4] > 0
    assert Bm25Index.from_texts([]).scores(["walk"]) == []
