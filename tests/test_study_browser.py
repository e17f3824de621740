"""The study kit as a user runs it: make a study, a scripted rater answers in Chromium, score it."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys

import imageio.v2 as imageio
import pytest

from tests.browser import browser_page, free_port, harmon_process, require_chromium

pytestmark = pytest.mark.slow

PROMPTS = [
    {"id": "w1", "text": "a person waves with the right hand <i>twice</i>", "preds": []},
    {"id": "n1", "text": "a person nods"},  # a study needs no predicates
]


def _harmon(*args: str, timeout: int = 120, env: dict | None = None) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "harmon", *args], capture_output=True, text=True, timeout=timeout, env=env
    )


@pytest.fixture(scope="module")
def study(tmp_path_factory):
    root = tmp_path_factory.mktemp("study")
    prompts = root / "prompts.jsonl"
    prompts.write_text("".join(json.dumps(p) + "\n" for p in PROMPTS))
    out = root / "STUDY"
    done = _harmon(
        "study",
        "make",
        str(prompts),
        "--modes",
        "harmon,none",
        "--out",
        str(out),
        "--size",
        "96",
        "--duration",
        "2",
        timeout=600,
    )
    assert done.returncode == 0, done.stderr
    return out


def test_make_writes_every_item_and_mode_with_hidden_names(study):
    config = json.loads((study / "config.json").read_text())
    assert config["harmon"]["command"] == "study make" and config["modes"] == ["harmon", "none"]
    assert config["render"]["size"] == 96 and config["render"]["camera"] == "follow-heading"
    assert config["generation"]["duration"] == 2.0 and config["edit"]["llm"] == "offline"
    report = json.loads((study / "report.json").read_text())
    assert report["items"] == 2 and report["clips"] == 4 and report["stages_s"]["render"] > 0
    spec = json.loads((study / "study.json").read_text())
    assert [i["id"] for i in spec["items"]] == ["w1", "n1"] and spec["modes"] == ["harmon", "none"]
    for item in spec["items"]:
        assert sorted(c["mode"] for c in item["clips"]) == ["harmon", "none"]
        for clip in item["clips"]:
            assert clip["mode"] not in clip["video"] and clip["clip"] in clip["video"]
            frames = imageio.get_reader(study / clip["video"], format="ffmpeg")
            assert frames.get_meta_data()["size"] == (96, 96) and frames.count_frames() >= 60  # 2 s at 30 fps
            render = json.loads((study / clip["run"] / "render.json").read_text())
            assert render["camera"] == "follow-heading"
            assert (study / clip["run"] / "motion.npz").is_file()


def test_bad_study_folders_and_modes_fail_in_one_line(tmp_path):
    for args in (["study", "serve", str(tmp_path)], ["study", "score", str(tmp_path)]):
        done = _harmon(*args, timeout=120)
        assert done.returncode == 2 and "study.json" in done.stderr and len(done.stderr.strip().splitlines()) == 1
    prompts = tmp_path / "p.jsonl"
    prompts.write_text(json.dumps(PROMPTS[0]) + "\n")
    done = _harmon("study", "make", str(prompts), "--modes", "harmon,magic", "--out", str(tmp_path / "s"), timeout=120)
    assert done.returncode == 2 and "magic" in done.stderr and not (tmp_path / "s").exists()


def test_make_keeps_a_folder_of_other_files_and_replaces_its_own_study(tmp_path):
    prompts = tmp_path / "p.jsonl"
    prompts.write_text(json.dumps(PROMPTS[1]) + "\n")
    theirs = tmp_path / "theirs"
    theirs.mkdir()
    (theirs / "notes.txt").write_text("mine")
    args = ["study", "make", str(prompts), "--modes", "none", "--size", "64", "--duration", "1"]
    done = _harmon(*args, "--out", str(theirs))
    assert done.returncode == 2 and "not a Harmon output" in done.stderr
    assert sorted(p.name for p in theirs.iterdir()) == ["notes.txt"]
    ours = tmp_path / "ours"
    for _ in range(2):  # the second run replaces the first study
        done = _harmon(*args, "--out", str(ours))
        assert done.returncode == 0, done.stderr
    assert json.loads((ours / "study.json").read_text())["modes"] == ["none"]


@pytest.mark.browser
def test_a_scripted_rater_answers_every_item_and_the_score_matches(study, tmp_path):
    require_chromium()
    spec = json.loads((study / "study.json").read_text())
    mode_of = {c["clip"]: c["mode"] for item in spec["items"] for c in item["clips"]}
    port = free_port()
    with harmon_process(["study", "serve", str(study), "--port", str(port)], "http://") as (proc, line):
        assert f"http://127.0.0.1:{port}/" in line
        with browser_page(tmp_path / "profile") as (page, errors):
            page.goto(f"http://127.0.0.1:{port}/")
            page.fill("#rater", "rater one")
            page.click("#begin")
            for _ in spec["items"]:
                page.wait_for_selector("#item:not([hidden]) .clip video")
                text = page.inner_text("#text")
                assert text in [p["text"] for p in PROMPTS]  # shown as text, markup and all
                assert page.locator("#text i").count() == 0
                assert page.locator(".clip").count() == 2
                assert "harmon" not in page.content() and "none" not in page.inner_text("#clips")
                for box in page.locator(".clip").all():
                    mode = mode_of[box.get_attribute("data-clip")]
                    marks = ("head_fingers", "arms", "body") if mode == "harmon" else ("body",)
                    for aspect in marks:
                        box.locator(f"input[data-aspect={aspect}]").check()
                    if mode == "harmon":
                        box.locator("input[data-best]").check()
                previous = text
                page.click("#submit")
                page.wait_for_function(
                    "prev => document.getElementById('done').hidden === false || document.getElementById('text').textContent !== prev",
                    arg=previous,
                )
            page.wait_for_selector("#done:not([hidden])")
            assert "2 / 2" in page.inner_text("#progress")
            page.screenshot(path=str(tmp_path / "study.png"))
            assert not errors, errors
        proc.send_signal(signal.SIGINT)
        proc.communicate(timeout=30)
        assert proc.returncode == 0
    lines = (study / "answers.jsonl").read_text().splitlines()
    assert len(lines) == 2
    done = _harmon("study", "score", str(study), "--json", timeout=120)
    assert done.returncode == 0, done.stderr
    result = json.loads(done.stdout)
    rows = {m["mode"]: m for m in result["modes"]}
    assert (result["raters"], result["items"], result["answers"]) == (1, 2, 2)
    assert rows["harmon"]["normalized"] == 100.0 and rows["none"]["normalized"] == pytest.approx(33.3)
    assert rows["harmon"]["favoured"] == 100.0 and rows["none"]["favoured"] == 0.0
    assert rows["none"]["aspects"] == {"head_fingers": 0.0, "arms": 0.0, "body": 100.0}
    env = {**os.environ, "COLUMNS": "200"}
    table = _harmon("study", "score", str(study), timeout=120, env=env)
    assert "normalized score %" in table.stdout and "raters 1, items 2 of 2" in table.stdout
    row = next(line for line in table.stdout.splitlines() if "│ none" in line)
    assert "33.3" in row
