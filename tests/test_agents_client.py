"""The OpenAI-compatible client against a real scripted HTTP server: retries, timeouts, re-ask, clamping."""

from __future__ import annotations

import json
import logging

import pytest

from harmon.agents import AgentAnswerError, LlmOptions, LlmRequestError, Recorder, make_backend
from harmon.agents.backend import Image
from harmon.agents.client import OpenAICompatibleBackend
from harmon.agents.roles import classify, fingers, head
from harmon.errors import MissingDependencyError
from tests.chat_server import ChatServer, Reply

KEY = "sk-test-very-secret-4242"
HEAD_OUT_OF_RANGE = json.dumps(
    [
        {"keyframe": 10, "reasoning": "far left", "head_pitch": -35, "head_yaw": 95, "head_roll": 44},
        {"keyframe": 500, "reasoning": "beyond the end", "head_pitch": 0, "head_yaw": 0, "head_roll": 0},
    ]
)


@pytest.fixture(autouse=True)
def _key(monkeypatch):
    monkeypatch.setenv("HARMON_LLM_API_KEY", KEY)
    monkeypatch.delenv("OPENAI_API_KEY", raising=False)


def _backend(server: ChatServer, timeout: float = 5.0, retries: int = 3) -> OpenAICompatibleBackend:
    return OpenAICompatibleBackend(
        "test-model", base_url=server.base_url, timeout=timeout, retries=retries, backoff=0.01
    )


def test_out_of_range_head_numbers_are_clamped_and_keyframes_kept_inside_the_motion():
    with ChatServer(lambda role, body, n: Reply(f"Sure!\n```json\n{HEAD_OUT_OF_RANGE}\n```")) as server:
        keys = head(_backend(server), "a person looks far left", num_frames=100, fps=30)
    assert [k.keyframe for k in keys] == [0, 10, 99]
    assert (keys[1].head_pitch, keys[1].head_yaw, keys[1].head_roll) == (-20.0, 70.0, 20.0)
    assert (keys[0].head_pitch, keys[0].head_yaw, keys[0].head_roll) == (0.0, 0.0, 0.0)
    body = server.requests[0]["body"]
    assert "100 frames" in body["messages"][1]["content"] and "30 frames per second" in body["messages"][0]["content"]
    assert server.requests[0]["headers"]["authorization"] == f"Bearer {KEY}"


def test_malformed_json_gets_one_re_ask_with_the_problem_then_succeeds(tmp_path):
    answers = ['{"reasoning": "limb only", "judge": tru', '{"reasoning": "limb only", "judge": true}']
    with ChatServer(lambda role, body, n: Reply(answers[n])) as server:
        verdict = classify(_backend(server), "a person raises the right hand", Recorder(tmp_path))
    assert verdict.judge is True
    second = server.requests[1]["body"]["messages"]
    assert second[-2] == {"role": "assistant", "content": answers[0]}
    assert "could not be used" in second[-1]["content"]
    record = json.loads((tmp_path / "classify.json").read_text())
    assert [a["answer"] for a in record["attempts"]] == answers and "problem" in record["attempts"][0]


def test_a_second_unusable_answer_is_a_clear_failure():
    with ChatServer(lambda role, body, n: Reply('{"reasoning": "no verdict here"}')) as server:
        with pytest.raises(AgentAnswerError, match="classify agent: no usable answer after a re-ask: judge"):
            classify(_backend(server), "a person raises the right hand")
    assert len(server.requests) == 2


def test_429_then_success_is_retried():
    def script(role, body, n):
        if n == 0:
            return Reply(status=429, headers={"retry-after": "0"})
        return Reply('{"reasoning": "ok", "judge": false}')

    with ChatServer(script) as server:
        assert classify(_backend(server), "a person walks").judge is False
    assert len(server.requests) == 2


def test_a_timeout_is_retried_and_the_second_try_answers():
    def script(role, body, n):
        return Reply('{"reasoning": "ok", "judge": true}', delay=2.0 if n == 0 else 0.0)

    with ChatServer(script) as server:
        assert classify(_backend(server, timeout=0.4), "a person raises a hand").judge is True
    assert len(server.requests) == 2


def test_persistent_server_errors_give_up_with_the_status():
    with ChatServer(lambda role, body, n: Reply(status=503)) as server:
        with pytest.raises(LlmRequestError, match=r"HTTP 503.*gave up after 3 tries"):
            classify(_backend(server, retries=2), "a person raises a hand")
    assert len(server.requests) == 3


def test_an_authentication_error_fails_at_once_without_showing_the_key(caplog):
    caplog.set_level(logging.DEBUG)
    with ChatServer(lambda role, body, n: Reply(status=401)) as server:
        with pytest.raises(LlmRequestError, match="HTTP 401") as info:
            classify(_backend(server), "a person raises a hand")
    assert len(server.requests) == 1
    assert KEY not in str(info.value) and KEY not in caplog.text


def test_the_grid_travels_as_a_png_data_url():
    png = b"\x89PNG\r\n\x1a\n" + b"\x00" * 16
    entry = {
        "frame": [0, 1],
        "reasoning": "",
        "left_thumb_rot": "Outward",
        "right_thumb_rot": "inward",
        **{f"{s}_{f}": 120 for s in ("left", "right") for f in ("thumb", "index", "middle", "ring", "pinky")},
    }
    with ChatServer(lambda role, body, n: Reply(json.dumps([entry]))) as server:
        out = fingers(_backend(server), "fists", 90, 4, Image(png=png, label="frames.png"))
    parts = server.requests[0]["body"]["messages"][1]["content"]
    urls = [p["image_url"]["url"] for p in parts if p["type"] == "image_url"]
    assert len(urls) == 1 and urls[0].startswith("data:image/png;base64,iVBORw0KGgo")
    assert [e.frame for e in out] == [(0, 1), (1, 2), (2, 3)]  # the missing intervals repeat the given one
    assert out[0].right_index == 90.0 and out[0].left_thumb_rot == "outward"  # clamped, normalised


def test_backend_factory_names_and_missing_key(monkeypatch, tmp_path):
    assert type(make_backend(LlmOptions())).__name__ == "OfflineBackend"
    assert type(make_backend(LlmOptions(llm=f"replay:{tmp_path}"))).__name__ == "ReplayBackend"
    monkeypatch.delenv("HARMON_LLM_API_KEY")
    with pytest.raises(MissingDependencyError, match="HARMON_LLM_API_KEY or OPENAI_API_KEY"):
        make_backend(LlmOptions(llm="gpt-4o"))
    monkeypatch.setenv("OPENAI_API_KEY", "sk-other")
    backend = make_backend(LlmOptions(llm="openai:gpt-4o"))
    assert backend.model == "gpt-4o" and backend.label == "gpt-4o at api.openai.com"


def test_whether_a_backend_needs_pictures_is_its_own_property(tmp_path):
    assert make_backend(LlmOptions()).needs_images is False
    assert make_backend(LlmOptions(llm=f"replay:{tmp_path}")).needs_images is False
    assert make_backend(LlmOptions(llm="local-vlm", base_url="http://127.0.0.1:9/v1")).needs_images is True


@pytest.mark.parametrize("typo", ["ofline", "Offline", "offlne", "replay", "replai"])
def test_a_near_miss_of_a_keyword_is_not_taken_for_a_model_name(typo):
    from harmon.errors import InputError

    with pytest.raises(InputError, match=f"'{typo}' is not"):
        make_backend(LlmOptions(llm=typo, base_url="http://127.0.0.1:9/v1"))
    assert make_backend(LlmOptions(llm=f"openai:{typo}", base_url="http://127.0.0.1:9/v1")).model == typo
