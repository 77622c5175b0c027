"""Every subcommand's --help shows an example, and the example parses with
that subcommand's own parser (options and values that exist and are valid)."""

import importlib
import shlex

import pytest

from drake_susp.cli.common import join_range_options
from drake_susp.cli.main import SUBCOMMANDS, _parser


@pytest.mark.parametrize("name", SUBCOMMANDS)
def test_help_example_parses(name, tmp_path, capsys):
    example = importlib.import_module(f"drake_susp.cli.{name}").EXAMPLE
    parser = _parser()
    with pytest.raises(SystemExit) as exc:
        parser.parse_args([name.replace("_", "-"), "--help"])
    assert exc.value.code == 0 and "example:" in capsys.readouterr().out
    (tmp_path / "out").mkdir()
    for line in example.splitlines():
        argv = shlex.split(line.strip().replace("out/", f"{tmp_path}/out/"))
        assert argv[0] == "drake-susp"
        args = parser.parse_args(join_range_options(argv[1:]))
        assert args.func.__module__ == f"drake_susp.cli.{name}"
