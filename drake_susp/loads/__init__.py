"""drake_susp.loads."""
