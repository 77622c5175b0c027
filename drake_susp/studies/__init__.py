"""drake_susp.studies."""
