"""drake_susp.viz."""
