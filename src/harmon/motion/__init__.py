"""Human motion: the skeleton's canonical frame, importers and generators."""
