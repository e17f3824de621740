"""Torch missing, devices, and the seeded random source, as the command line sees them."""

from __future__ import annotations

import sys

import pytest
import torch

from harmon.cli import main
from harmon.errors import InputError, MissingDependencyError
from harmon.motion.generators.learned.runtime import require_torch, resolve_device, seeded_generator


@pytest.mark.parametrize("generator", ["mdm", "momask"])
def test_without_torch_the_command_says_how_to_install_it_in_one_line(generator, monkeypatch, capsys, tmp_path):
    monkeypatch.setitem(sys.modules, "torch", None)  # `import torch` now fails as if it were not installed
    with pytest.raises(MissingDependencyError, match=r"harmon\[learned\]"):
        require_torch("the mdm generator")
    flag = "--model" if generator == "mdm" else "--checkpoints"
    code = main(["generate", "x", "--generator", generator, flag, str(tmp_path), "--out", str(tmp_path / "o")])
    err = capsys.readouterr().err
    assert code == 2 and err.count("\n") == 1 and "Traceback" not in err
    assert f"the {generator} generator needs torch: pip install 'harmon[learned]'" in err
    assert not (tmp_path / "o").exists()


def test_devices():
    assert resolve_device("cpu") == "cpu"
    assert resolve_device(None) == ("cuda" if torch.cuda.is_available() else "cpu")
    with pytest.raises(InputError, match="must be one of cpu, cuda"):
        resolve_device("tpu")
    if not torch.cuda.is_available():
        with pytest.raises(InputError, match="sees no CUDA device"):
            resolve_device("cuda")


def test_seeded_generator_repeats():
    a, b = seeded_generator(7, "cpu"), seeded_generator(7, "cpu")
    assert torch.equal(torch.randn(5, generator=a), torch.randn(5, generator=b))
