"""drake_susp.core."""
