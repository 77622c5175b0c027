"""drake_susp.dynamics."""
