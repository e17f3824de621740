"""``harmon robots``: the built-in robots with their degrees of freedom per group and their hands."""

from __future__ import annotations


def run() -> None:
    """List the built-in robots: DoF per joint group and hands (give your own with --robot PATH/spec.toml)."""
    from rich.table import Table

    from harmon.commands.common import console
    from harmon.robots import available, load_robot
    from harmon.robots.check import hands_summary

    table = Table("name", "robot", "legs", "waist", "head", "arms", "hands")
    for name in available():
        robot = load_robot(name)
        groups = robot.spec.groups
        arms = f"{len(groups['left_arm'])} + {len(groups['right_arm'])}"
        table.add_row(
            name,
            robot.spec.title,
            str(len(groups["legs"])),
            str(len(groups["waist"])),
            str(len(groups["head"])),
            arms,
            hands_summary(robot),
        )
    shown = console()
    shown.print(table)
    shown.print("Your own robot: harmon robot init URDF --out spec.toml, then --robot spec.toml")
