"""The file generator: any importer's motion, with the description attached."""

from __future__ import annotations

import pytest

from harmon.errors import InputError
from harmon.motion.generators import get_generator
from harmon.skeleton import INDEX
from tests.human_body import write_results


def test_bvh_file_with_the_given_text(shared_data):
    path = shared_data / "bandai" / "dataset-2_wave-right-hand_normal_001.bvh"
    result = get_generator("file", motion_file=path).generate("wave hello", duration=3.0)
    assert result.human.text == "wave hello" and result.human.num_frames == 91
    assert result.plan["format"] == "bvh" and result.plan["fit"] == "trimmed"
    assert result.plan["motion_file"] == str(path)
    assert result.unparsed == ()


def test_mdm_sample_keeps_its_own_prompt_when_no_text(tmp_path):
    path = write_results(tmp_path / "results.npy")
    result = get_generator("file", motion_file=path, sample=1).generate("")
    assert result.human.text == "a person walks forward and raises the right hand"
    assert result.plan["format"] == "mdm" and result.plan["sample"] == 1
    assert result.human.num_frames == 41 and result.human.joints[-1, INDEX["pelvis"], 0] > 1.9


def test_missing_motion_file():
    with pytest.raises(InputError, match="pass --motion-file"):
        get_generator("file")
    with pytest.raises(InputError, match="no such motion file"):
        get_generator("file", motion_file="/nonexistent/motion.bvh").generate("x")
