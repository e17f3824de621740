"""Dynamics of robot motions: inverse dynamics, contacts, support polygons, and the filter that
makes a retargeted motion dynamically consistent."""
