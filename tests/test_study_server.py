"""The study server validates every request, keeps running after bad ones, and stores answers at once."""

from __future__ import annotations

import http.client
import json
import shutil
import socket

import numpy as np
import pytest

from harmon.render.video import write_video
from harmon.study.server import MAX_BODY, make_server, serve_in_thread
from harmon.study.spec import ANSWERS_FILE, STUDY_FILE, Clip, Item, Study
from harmon.study.store import AnswerStore

TOKENS = (("a1a1a1a1a1a1", "harmon"), ("b2b2b2b2b2b2", "none"))


def make_study_folder(folder, texts=("a person waves <script>alert(1)</script>", "a person nods")):
    """A study of ``texts`` x two modes with real (tiny, blank) H.264 videos."""
    items = []
    for n, text in enumerate(texts):
        clips = []
        for token, mode in TOKENS:
            token = f"{token[:10]}{n:02d}"
            video = folder / "media" / f"item_{n:03d}" / f"{token}.mp4"
            video.parent.mkdir(parents=True, exist_ok=True)
            write_video(video, (np.full((32, 32, 3), 40 * k, np.uint8) for k in range(5)), 10.0, (32, 32))
            clips.append(
                Clip(clip=token, mode=mode, video=str(video.relative_to(folder)), run=f"runs/item_{n:03d}/{mode}")
            )
        items.append(Item(id=f"p{n}", text=text, clips=tuple(clips)))
    study = Study.model_validate(
        {
            "schema": "harmon.study/1",
            "prompts": "p.jsonl",
            "modes": ["harmon", "none"],
            "robot": "gr1t1",
            "seed": 0,
            "items": items,
        }
    )
    (folder / STUDY_FILE).write_text(study.model_dump_json(by_alias=True))
    return study


@pytest.fixture(scope="module")
def template(tmp_path_factory):
    folder = tmp_path_factory.mktemp("study")
    return make_study_folder(folder), folder


@pytest.fixture
def served(template, tmp_path):
    study, source = template
    shutil.copytree(source, tmp_path, dirs_exist_ok=True)
    server = make_server(tmp_path, port=0)
    serve_in_thread(server)
    yield study, server.server_address[1], tmp_path
    server.shutdown()
    server.server_close()


def _request(port, method, path, body=None, headers=None):
    conn = http.client.HTTPConnection("127.0.0.1", port, timeout=10)
    conn.request(method, path, body=body, headers=headers or {})
    reply = conn.getresponse()
    data = reply.read()
    conn.close()
    return reply.status, dict(reply.getheaders()), data


def _answer(study, item=0, rater="ann", best=None):
    it = study.items[item]
    scores = {c.clip: {"head_fingers": c.mode == "harmon", "arms": True, "body": False} for c in it.clips}
    return {"rater": rater, "item": it.id, "scores": scores, "best": best or [it.clips[0].clip]}


def _post(port, value, ctype="application/json"):
    body = value if isinstance(value, bytes) else json.dumps(value).encode()
    return _request(port, "POST", "/api/answers", body, {"Content-Type": ctype})


def test_items_hide_the_modes_and_the_page_is_served_with_a_strict_policy(served):
    study, port, _ = served
    status, headers, body = _request(port, "GET", "/api/study?rater=ann")
    assert status == 200
    items = json.loads(body)["items"]
    assert [i["id"] for i in items] == ["p0", "p1"] and items[0]["text"] == study.items[0].text
    assert b"harmon" not in body and b"none" not in body and b"runs/" not in body
    assert [c["label"] for c in items[0]["clips"]] == ["A", "B"]
    status, headers, page = _request(port, "GET", "/")
    assert status == 200 and "script-src 'self'" in headers["Content-Security-Policy"]
    assert b'<script src="/study.js"></script>' in page
    assert _request(port, "GET", "/study.js")[0] == 200


def test_answers_are_stored_one_line_each_before_the_reply(served):
    study, port, folder = served
    status, _, body = _post(port, _answer(study, 0))
    assert status == 200 and json.loads(body)["progress"] == {
        "rater": "ann",
        "answered": 1,
        "items": 2,
        "remaining": ["p1"],
    }
    lines = (folder / ANSWERS_FILE).read_text().splitlines()
    assert len(lines) == 1 and json.loads(lines[0])["item"] == "p0"
    _post(port, _answer(study, 0, best=[study.items[0].clips[1].clip]))  # answered again: the last one counts
    assert len(AnswerStore(folder / ANSWERS_FILE).latest()) == 1
    progress = json.loads(_request(port, "GET", "/api/progress")[2])
    assert progress == {"items": 2, "answers": 1, "raters": {"ann": 1}}


@pytest.mark.parametrize(
    ("body", "ctype", "status", "message"),
    [
        (b"{not json", "application/json", 400, "not JSON"),
        (b"[]", "application/json", 400, "answer"),
        ({"rater": "ann"}, "application/json", 400, "item"),
        ("extra", "application/json", 400, "Extra inputs"),
        ("wrong-clip", "application/json", 400, "every clip"),
        ("no-best", "application/json", 400, "best"),
        ("string-bool", "application/json", 400, "boolean"),
        ("long-name", "application/json", 400, "rater"),
        ("unknown-item", "application/json", 400, "no such item"),
        ("ok", "text/plain", 415, "application/json"),
        (b"x" * (MAX_BODY + 1), "application/json", 413, "at most"),
    ],
)
def test_bad_answers_are_refused_with_a_reason_and_nothing_is_stored(served, body, ctype, status, message):
    study, port, folder = served
    good = _answer(study)
    clips = list(good["scores"])
    cases = {
        "extra": {**good, "admin": True},
        "wrong-clip": {
            **good,
            "scores": {clips[0]: good["scores"][clips[0]], "ffffffffffff": good["scores"][clips[1]]},
        },
        "no-best": {**good, "best": []},
        "string-bool": {**good, "scores": {c: {"head_fingers": "yes", "arms": True, "body": True} for c in clips}},
        "long-name": {**good, "rater": "x" * 65},
        "unknown-item": {**good, "item": "../study"},
        "ok": good,
    }
    value = cases.get(body, body) if isinstance(body, str) else body
    got, _, reply = _post(port, value, ctype)
    assert got == status and message in json.loads(reply)["error"]
    assert not (folder / ANSWERS_FILE).exists()
    assert _request(port, "GET", "/api/progress?rater=ann")[0] == 200  # still serving


def test_paths_methods_and_garbage_do_not_reach_files_or_stop_the_server(served):
    study, port, _ = served
    for path in (
        "/study.json",
        "/answers.jsonl",
        "/media/../study.json",
        "/media/a1a1a1a1a100.mp4/..",
        "/%2e%2e/study.json",
    ):
        assert _request(port, "GET", path)[0] == 404, path
    assert _request(port, "DELETE", "/api/answers")[0] == 405
    assert _request(port, "GET", "/api/study")[0] == 400  # no rater
    assert _request(port, "GET", "/api/progress?rater=" + "x" * 80)[0] == 400
    assert _request(port, "GET", "/" + "a" * 5000)[0] == 414
    for garbage in (
        b"\x16\x03\x01\x02\x00\x01\x00\x01\xfc\x03\x03",
        b"GET\r\n\r\n",
        b"POST /api/answers HTTP/1.1\r\nContent-Length: 99\r\nContent-Type: application/json\r\n\r\n{",
    ):
        with socket.create_connection(("127.0.0.1", port), timeout=5) as s:
            s.sendall(garbage)
            s.shutdown(socket.SHUT_WR)
            s.recv(1024)
    status, headers, body = _request(
        port, "GET", f"/media/{study.items[0].clips[0].clip}.mp4", headers={"Range": "bytes=0-9"}
    )
    assert status == 206 and len(body) == 10 and headers["Content-Range"].startswith("bytes 0-9/")
    assert _request(port, "GET", "/media/a1a1a1a1a100.mp4", headers={"Range": "bytes=99999-"})[0] == 416
    assert _request(port, "GET", "/api/progress")[0] == 200


def test_a_cut_last_line_is_skipped_when_reading(template, tmp_path):
    study, _ = template
    store = AnswerStore(tmp_path / ANSWERS_FILE)
    from harmon.study.spec import Answer

    store.append(Answer.model_validate(_answer(study)))
    with open(tmp_path / ANSWERS_FILE, "a") as f:
        f.write('{"rater": "ann", "item": "p1", "sco')  # a crash in the middle of a line
    assert [r["item"] for r in store.read()] == ["p0"]
