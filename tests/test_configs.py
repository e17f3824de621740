"""A config field declares an option once: its choices, range and help, checked where it is built."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Literal

import pytest

from harmon.configs import When, check_fields, config_from, declared, literal_choices, option, range_text, read_paths
from harmon.errors import InputError


@dataclass(frozen=True)
class Lamp:
    """A toy component's options."""

    colour: Literal["red", "green"] = option("red", help="Colour of the light.")
    power: float = option(40.0, help="Power.", low=1, high=100, unit="W")
    count: int | None = option(None, help="How many.", low=1)
    blink: bool = option(False, help="Blink.", when=When("colour", ("red",)))
    plan: Path | None = option(None, help="A file to read.", reads=True)
    internal: dict[str, float] = field(default_factory=dict)  # no flag: a library option only

    def __post_init__(self) -> None:
        check_fields(self)


def test_fields_declare_flags_choices_and_ranges():
    items = {d.name: d for d in declared(Lamp)}
    assert list(items) == ["colour", "power", "count", "blink", "plan"]  # internal has no flag
    assert items["colour"].choices == ("red", "green") and items["colour"].flag == "--colour"
    assert range_text(items["power"].spec) == "1 to 100 W" and range_text(items["count"].spec) == "at least 1"
    assert items["blink"].spec.when is not None and items["blink"].spec.when.said == "with --colour red"
    assert literal_choices(Literal["a", "b"] | None) == ("a", "b") and literal_choices(int) == ()


@pytest.mark.parametrize(
    ("values", "message"),
    [
        ({"colour": "blue"}, "--colour: must be one of red, green; got 'blue'"),
        ({"power": 0.5}, "--power: must be between 1 and 100 W, got 0.5"),
        ({"power": float("nan")}, "--power: must be between 1 and 100 W, got nan"),
        ({"power": "bright"}, "--power: must be a number, got 'bright'"),
        ({"count": 0}, "--count: must be at least 1, got 0"),
    ],
)
def test_a_value_outside_its_field_is_refused_naming_the_flag(values, message):
    with pytest.raises(InputError) as caught:
        Lamp(**values)
    assert str(caught.value) == message


def test_unknown_options_are_refused_naming_the_valid_ones():
    assert config_from(Lamp, {"power": 60.0}, "lamp").power == 60.0
    with pytest.raises(InputError, match=r"lamp: unknown option\(s\) \['watts'\]; valid: colour, power, count"):
        config_from(Lamp, {"watts": 60}, "lamp")
    assert read_paths(Lamp(plan=Path("p.json"))) == [Path("p.json")] and read_paths(Lamp()) == []


@pytest.mark.parametrize("name", ["composer", "library", "file", "mdm", "momask"])
def test_every_generator_refuses_an_option_it_does_not_take(name):
    from harmon.motion.generators import get_generator

    with pytest.raises(InputError, match=rf"^{name}: unknown option\(s\) \['colour'\]; valid: "):
        get_generator(name, colour="red")


def test_the_generators_share_one_declaration_of_the_learned_options():
    from harmon.motion.generators.learned.config import MdmConfig, MomaskConfig

    mdm = {d.name: d.spec for d in declared(MdmConfig)}
    momask = {d.name: d.spec for d in declared(MomaskConfig)}
    shared = set(mdm) & set(momask)
    assert shared == {"clip", "steps", "guidance", "device"} and all(mdm[n] is momask[n] for n in shared)
