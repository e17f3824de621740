"""The library generator: labels, BM25 retrieval on the Bandai clips, duration fitting, lazy parsing."""

from __future__ import annotations

import json

import numpy as np
import pytest

from harmon.errors import InputError
from harmon.motion.generators import get_generator
from harmon.motion.generators.library import LibraryGenerator
from harmon.motion.generators.library_index import name_labels, scan_library
from harmon.skeleton import INDEX
from tests.human_body import swaying_motion_yup


@pytest.fixture(scope="module")
def bandai(shared_data):
    return get_generator("library", library=shared_data / "bandai")


def above(joints, joint, reference):
    """(T,) [m] height of ``joint`` over ``reference``."""
    return joints[:, INDEX[joint], 2] - joints[:, INDEX[reference], 2]


def test_labels_from_bandai_file_names(bandai):
    labels = {c.path.name: c.label for c in bandai.clips}
    assert len(labels) == 23
    assert labels["dataset-2_wave-right-hand_normal_001.bvh"] == "wave right hand"
    assert labels["dataset-1_walk-back_normal_001.bvh"] == "walk back"
    assert {c.label_from for c in bandai.clips} == {"file name"}


def test_wave_with_the_right_hand_retrieves_the_right_hand_wave(bandai):
    result = bandai.generate("wave with the right hand")
    assert result.plan["chosen"]["file"] == "dataset-2_wave-right-hand_normal_001.bvh"
    ranking = result.plan["ranking"]
    assert len(ranking) == 5 and [r["score"] for r in ranking] == sorted((r["score"] for r in ranking), reverse=True)
    assert ranking[0]["score"] > ranking[1]["score"]
    joints = result.human.joints
    assert above(joints, "r_wrist", "r_shoulder").max() > 0.25  # the right hand goes over the shoulder
    assert above(joints, "l_wrist", "l_shoulder").max() < -0.3  # the left stays down
    assert result.human.text == "wave with the right hand" and result.human.fps == 30.0
    json.dumps(result.plan)  # the plan is JSON-serialisable


def test_bow_politely_retrieves_the_bow(bandai):
    result = bandai.generate("Bow politely.")
    assert result.plan["chosen"]["label"] == "bow"
    assert result.unparsed == ("politely",)
    joints = result.human.joints
    lean = joints[:, INDEX["head"], 0] - joints[:, INDEX["pelvis"], 0]
    assert lean.max() - lean[0] > 0.15  # the head comes forward of the pelvis: a forward bow


def test_paraphrases_pick_the_matching_clip(bandai):
    cases = {
        "a person walks backwards": "walk back",
        "someone raises the left arm": "raise up left hand",
        "the man kicks": "kick",
        "walking while turning right": "walk turn right",
    }
    for text, label in cases.items():
        assert bandai.generate(text).plan["chosen"]["label"] == label, text


def test_duration_trims_or_loops_with_the_root_continued(bandai):
    short = bandai.generate("walk", duration=2.0)
    assert short.human.num_frames == 61 and short.plan["fit"] == "trimmed"
    long = bandai.generate("walk", duration=15.0)  # the clip is 6.5 s
    assert long.human.num_frames == 451 and long.plan["fit"] == "looped"
    pelvis = long.human.joints[:, INDEX["pelvis"]]
    assert np.linalg.norm(np.diff(pelvis[:, :2], axis=0), axis=1).max() < 0.1  # no jump at a seam
    assert pelvis[-1, 0] > 15.0  # about 1.2 m/s for 15 s, still forward


def test_no_match_and_bad_libraries(bandai, tmp_path):
    with pytest.raises(InputError, match="no clip's label shares a word with 'do a backflip'"):
        bandai.generate("do a backflip")
    with pytest.raises(InputError, match="pass --library"):
        get_generator("library")
    with pytest.raises(InputError, match="must be a folder"):
        LibraryGenerator(library=tmp_path / "absent")
    with pytest.raises(InputError, match="no labelled motion files"):
        LibraryGenerator(library=tmp_path)


def test_index_is_lazy_and_annotations_override_names(shared_data, tmp_path):
    (tmp_path / "broken_jump.bvh").write_text("HIERARCHY\nROOT Hips {")  # never parsed unless chosen
    (tmp_path / "clip_a.bvh").symlink_to(shared_data / "bandai" / "dataset-2_wave-left-hand_normal_001.bvh")
    np.save(tmp_path / "clip_b.npy", swaying_motion_yup(frames=41))
    (tmp_path / "labels.tsv").write_text(
        "clip_a.bvh\tgreet someone with the left hand\nclip_b.npy\ta person strolls ahead\n"
    )
    library = LibraryGenerator(library=tmp_path)
    assert {c.name: c.label_from for c in library.clips}["clip_a.bvh"] == "labels.tsv"
    assert library.generate("say hello with the left hand").plan["chosen"]["file"] == "clip_a.bvh"
    walk = library.generate("someone walks forward", duration=1.0)
    assert walk.plan["chosen"]["file"] == "clip_b.npy" and walk.human.fps == 20.0
    with pytest.raises(InputError, match="broken_jump.bvh"):
        library.generate("jump")
    (tmp_path / "labels.tsv").unlink()
    (tmp_path / "labels.json").write_text(json.dumps({"clip_b.npy": ["a person jogs", "running"]}))
    assert LibraryGenerator(library=tmp_path).rank("run")[0][0].name == "clip_b.npy"


def test_humanml3d_caption_files(tmp_path):
    (tmp_path / "new_joints").mkdir()
    (tmp_path / "texts").mkdir()
    np.save(tmp_path / "new_joints" / "000001.npy", swaying_motion_yup())
    (tmp_path / "texts" / "000001.txt").write_text("a person walks forward#a/DET person/NOUN#0.0#0.0\n")
    clips = scan_library(tmp_path)
    assert [(c.name, c.label, c.label_from) for c in clips] == [
        ("new_joints/000001.npy", "a person walks forward", "caption file")
    ]


def test_name_labels_drop_numbered_and_shared_fields(tmp_path):
    paths = [tmp_path / "set-1_walk_happy_001.bvh", tmp_path / "set-1_jump-high_happy_002.bvh"]
    assert list(name_labels(paths).values()) == ["walk", "jump high"]
    assert list(name_labels([tmp_path / "wave_normal.bvh"]).values()) == ["wave normal"]
