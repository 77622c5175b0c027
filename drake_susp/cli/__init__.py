"""The ``drake-susp`` command line (``drake_susp.cli.main:main``)."""
