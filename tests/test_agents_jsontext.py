"""JSON is found in fenced blocks, bare text, or after chatter; none at all is a clear error."""

from __future__ import annotations

import pytest

from harmon.agents.jsontext import NoJsonError, extract_json


def test_fenced_bare_and_embedded_json():
    assert extract_json('Here you go:\n```json\n{"judge": true}\n```\nHope it helps') == {"judge": True}
    assert extract_json("```\n[1, 2]\n```") == [1, 2]
    assert extract_json('[{"frame": 0}]') == [{"frame": 0}]
    assert extract_json('I think {"a": "b}c", "n": [1, {"x": 2}]} is right') == {"a": "b}c", "n": [1, {"x": 2}]}
    assert extract_json('```json\n{"a": 1,}\n```') == {"a": 1}  # a trailing comma is forgiven
    text = '```python\nprint(1)\n```\n```json\n{"ok": 1}\n```'
    assert extract_json(text) == {"ok": 1}


@pytest.mark.parametrize("reply", ["", "no json here", '{"judge": tru', "```json\n{broken\n```"])
def test_no_json_raises(reply):
    with pytest.raises(NoJsonError):
        extract_json(reply)
