"""The synthesiser's parts: one module per group of behaviours (how each kind is timed and drawn),
the pose buffer they write into, the gait, the feet, and the composition into joint positions.
``harmon.motion.generators.composer.synthesis`` runs them in order."""
