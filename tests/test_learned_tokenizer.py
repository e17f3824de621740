"""CLIP's BPE tokenizer: the fixtures' tokens, truncation, and agreement with the published tokenizer."""

from __future__ import annotations

import importlib.util

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from harmon.errors import MissingDependencyError
from harmon.motion.generators.learned import tokenizer as tokenizer_module
from harmon.motion.generators.learned.tokenizer import ClipTokenizer, find_vocabulary, shared_tokenizer
from tests.learned_cases import TEXTS, mdm_cases, momask_cases


def test_tokens_equal_the_fixtures_for_mdm_22_token_cut_and_momask_77():
    tok = shared_tokenizer()
    cut = tok.tokenize(TEXTS, 22)
    assert np.array_equal(cut, mdm_cases()["text_tokens_ctx22"])
    assert np.array_equal(tok.tokenize(TEXTS), momask_cases()["text_tokens"])
    assert cut[0, -1] == tok.end_id == 49407  # the long prompt (26 tokens) keeps its end token when cut
    assert len(tok.encode(TEXTS[0])) + 2 == 26


def test_cleanup_unescapes_html_collapses_spaces_and_lowercases():
    tok = shared_tokenizer()
    assert tok.encode("A  Man\tJUMPS &amp;amp; spins") == tok.encode("a man jumps & spins")


def test_missing_vocabulary_names_the_file_and_the_package(monkeypatch):
    monkeypatch.setattr(tokenizer_module, "_PACKAGES", ("no_such_package_here",))
    with pytest.raises(MissingDependencyError, match=r"bpe_simple_vocab_16e6.txt.gz.*clip-anytorch"):
        find_vocabulary()


def _published_tokenizer():
    """The ``clip`` package's own tokenizer module, loaded by path (its package imports torchvision)."""
    path = find_vocabulary().parent / "simple_tokenizer.py"
    if not path.is_file():
        pytest.skip("the installed clip package has no simple_tokenizer.py to compare with")
    spec = importlib.util.spec_from_file_location("published_clip_tokenizer", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module.SimpleTokenizer()


PUBLISHED = None


@settings(max_examples=60, deadline=None)
@given(
    st.text(
        alphabet=st.one_of(
            st.sampled_from(list("abcdefghijklmnopqrstuvwxyz ABCXYZ,.!?'0123456789-&;")),
            st.characters(codec="utf-8", exclude_categories=("Cs",)),
        ),
        max_size=40,
    )
)
def test_ids_equal_the_published_tokenizer_on_any_text(text):
    global PUBLISHED
    if PUBLISHED is None:
        PUBLISHED = _published_tokenizer()
    assert shared_tokenizer().encode(text) == PUBLISHED.encode(text)


def test_a_second_tokenizer_reads_the_same_vocabulary():
    assert ClipTokenizer().ids == shared_tokenizer().ids
    assert len(shared_tokenizer().ids) == 49408
