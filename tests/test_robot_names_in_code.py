"""Robots are data: no GR1 joint or link name (nor name pattern) is written in code outside the specs."""

from __future__ import annotations

import io
import re
import tokenize
import xml.etree.ElementTree as ET
from pathlib import Path

from harmon.robots.urdf import fourier_urdf

SRC = Path(__file__).resolve().parents[1] / "src" / "harmon"
# fragments that spell a GR1 name piecewise: f"{side}_wrist_{axis}_joint", "L_" hand prefixes
PATTERNS = re.compile(r"^[LR]_$|_wrist_|_shoulder_roll|_joint$|_link$")


def _gr1_names() -> set[str]:
    names: set[str] = set()
    for stem in ("gr1t1_fourier_hand_6dof", "gr1t2_fourier_hand_6dof"):
        root = ET.parse(fourier_urdf(stem)).getroot()
        names |= {e.attrib["name"] for e in root.iter() if e.tag in ("joint", "link")}
    return names


def _code_files() -> list[Path]:
    return [p for p in SRC.rglob("*") if p.suffix in (".py", ".txt") and "specs" not in p.relative_to(SRC).parts]


def test_no_gr1_joint_or_link_name_in_code_docstrings_or_prompts():
    words = re.compile(r"\b(" + "|".join(sorted(map(re.escape, _gr1_names()), key=len, reverse=True)) + r")\b")
    found = [
        f"{p.relative_to(SRC)}:{i}: {m.group(0)}"
        for p in _code_files()
        for i, line in enumerate(p.read_text().splitlines(), 1)
        for m in words.finditer(line)
    ]
    assert not found, "GR1 names belong in robots/specs/*.toml:\n" + "\n".join(found)


def test_no_string_in_code_builds_a_gr1_style_joint_name():
    found = []
    for path in (p for p in _code_files() if p.suffix == ".py"):
        for tok in tokenize.generate_tokens(io.StringIO(path.read_text()).readline):
            if tok.type == tokenize.STRING or tok.type == getattr(tokenize, "FSTRING_MIDDLE", -1):
                body = tok.string.strip("\"'frb")
                if "\n" not in body and PATTERNS.search(body):
                    found.append(f"{path.relative_to(SRC)}:{tok.start[0]}: {tok.string}")
    assert not found, "joint names come from the robot spec:\n" + "\n".join(found)
