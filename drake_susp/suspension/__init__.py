"""drake_susp.suspension."""
