"""drake_susp.cli.main."""
