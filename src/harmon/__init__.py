"""Harmon: language to whole-body humanoid motion."""

__version__ = "0.1.0"
