"""The six roles of the editing loop, and the composer's planner; each builds its request and returns a
validated answer."""

from harmon.agents.roles.adjust import adjust
from harmon.agents.roles.classify import classify
from harmon.agents.roles.fingers import fingers
from harmon.agents.roles.head import head
from harmon.agents.roles.judge import judge
from harmon.agents.roles.plan import plan
from harmon.agents.roles.split import split

__all__ = ["adjust", "classify", "fingers", "head", "judge", "plan", "split"]
