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


def _join(port, rater="ann"):
    """The token the server gives a new rater."""
    status, _, body = _request(
        port, "POST", "/api/raters", json.dumps({"rater": rater}).encode(), {"Content-Type": "application/json"}
    )
    assert status == 200, body
    reply = json.loads(body)
    assert reply["rater"] == rater and len(reply["token"]) >= 32
    return reply["token"]


def _post(port, value, ctype="application/json", token=None):
    body = value if isinstance(value, bytes) else json.dumps(value).encode()
    headers = {"Content-Type": ctype}
    if token is not None:
        headers["Authorization"] = f"Bearer {token}"
    return _request(port, "POST", "/api/answers", body, headers)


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
    token = _join(port)
    status, _, body = _post(port, _answer(study, 0), token=token)
    assert status == 200 and json.loads(body)["progress"] == {
        "rater": "ann",
        "answered": 1,
        "items": 2,
        "remaining": ["p1"],
    }
    lines = (folder / ANSWERS_FILE).read_text().splitlines()
    assert len(lines) == 1 and json.loads(lines[0])["item"] == "p0"
    _post(port, _answer(study, 0, best=[study.items[0].clips[1].clip]), token=token)  # again: the last one counts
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
    got, _, reply = _post(port, value, ctype, token=_join(port))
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


def test_each_rater_answers_only_with_their_own_token(served):
    study, port, folder = served
    ann, bob = _join(port, "ann"), _join(port, "bob")
    taken = _request(port, "POST", "/api/raters", b'{"rater": "ann"}', {"Content-Type": "application/json"})
    assert taken[0] == 409 and "taken" in json.loads(taken[2])["error"]
    for token, status, said in (
        (None, 401, "token"),
        (bob, 403, "does not belong"),
        ("", 401, "token"),
        ("x" * 40, 403, "does not belong"),
    ):
        got, _, reply = _post(port, _answer(study, 0, rater="ann"), token=token)
        assert got == status and said in json.loads(reply)["error"], (token, got)
    assert not (folder / ANSWERS_FILE).exists()  # nobody overwrote ann's answers
    assert _post(port, _answer(study, 0, rater="ann"), token=ann)[0] == 200
    assert _post(port, _answer(study, 1, rater="bob"), token=bob)[0] == 200
    assert sorted(AnswerStore(folder / ANSWERS_FILE).latest()) == [("ann", "p0"), ("bob", "p1")]
    kept = (folder / "raters.json").read_text()
    assert ann not in kept and bob not in kept  # only digests are kept in the study folder
    for bad in (b'{"rater": ""}', b'{"rater": 3}', b'{"rater": "a", "admin": 1}', b"[", b'{"rater": "\\u0007"}'):
        got = _request(port, "POST", "/api/raters", bad, {"Content-Type": "application/json"})[0]
        assert got == 400, bad
    assert _request(port, "GET", "/api/progress?rater=ann")[0] == 200  # still serving


def test_a_query_with_too_many_fields_is_a_bad_request_and_the_server_goes_on(served, caplog):
    _, port, _ = served
    query = "&".join(f"f{k}=1" for k in range(11))
    with caplog.at_level("INFO", logger="harmon.study.server"):
        for path in (f"/api/study?rater=ann&{query}", f"/api/progress?{query}"):
            status, _, body = _request(port, "GET", path)
            assert status == 400 and "at most 10 query fields" in json.loads(body)["error"]
    assert not [r for r in caplog.records if r.levelname == "ERROR"]  # no stack trace logged
    assert _request(port, "GET", "/api/study?rater=ann")[0] == 200


@pytest.mark.parametrize("video", ["/etc/passwd.mp4", "../outside.mp4", "media/../../outside.mp4", "media\\x.mp4"])
def test_a_study_file_naming_a_video_outside_its_folder_is_refused(template, tmp_path, video):
    from harmon.errors import InputError

    _, source = template
    shutil.copytree(source, tmp_path, dirs_exist_ok=True)
    raw = json.loads((tmp_path / STUDY_FILE).read_text())
    raw["items"][0]["clips"][0]["video"] = video
    (tmp_path / STUDY_FILE).write_text(json.dumps(raw))
    with pytest.raises(InputError, match="not a Harmon study file"):
        make_server(tmp_path, port=0)


def test_a_video_linked_from_outside_the_study_folder_is_refused(template, tmp_path):
    from harmon.errors import InputError

    study, source = template
    shutil.copytree(source, tmp_path / "study")
    secret = tmp_path / "secret.mp4"
    secret.write_bytes(b"not for raters")
    video = tmp_path / "study" / study.items[0].clips[0].video
    video.unlink()
    video.symlink_to(secret)
    with pytest.raises(InputError, match="inside the study folder"):
        make_server(tmp_path / "study", port=0)


def test_serve_prints_where_raters_reach_it_and_sigterm_claims_no_output(template, tmp_path):
    import signal

    from tests.browser import free_port, harmon_process

    _, source = template
    shutil.copytree(source, tmp_path, dirs_exist_ok=True)
    port = free_port()
    args = ["study", "serve", str(tmp_path), "--port", str(port), "--host", "0.0.0.0"]
    with harmon_process(args, "http://") as (proc, line):
        assert f"http://{socket.gethostname()}:{port}/" in line and "every address" in line, line
        query = "&".join(f"f{k}=1" for k in range(20))
        assert _request(port, "GET", f"/api/progress?{query}")[0] == 400  # malformed, and it goes on
        assert _request(port, "GET", "/api/progress")[0] == 200
        proc.send_signal(signal.SIGTERM)
        _, err = proc.communicate(timeout=60)
    assert proc.returncode == 143 and err.strip().splitlines() == ["harmon: terminated: stopped by SIGTERM"], err
