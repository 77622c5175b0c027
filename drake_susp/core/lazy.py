"""Lazy re-exports for package ``__init__`` modules (PEP 562).

A package lists which submodule provides each public name; the submodule is
imported the first time one of its names is used, so ``import drake_susp``
(and every subcommand of the CLI) pays only for what it touches.

Kept hand-written (30 lines) rather than depending on ``lazy_loader``
(SPEC 1, same ``attach`` shape, 0.3 ms to import): one more runtime
dependency for this alone is not worth it, and ``tests/test_layering.py``
reads these tables to check the arrows.  Swapping in
``lazy_loader.attach(__name__, submod_attrs=...)`` is a one-line change per
``__init__``.
"""

import importlib
import importlib.util

__all__ = ["lazy_exports"]


def lazy_exports(package, exports):
    """``(__getattr__, __dir__, __all__)`` for ``package`` (its ``__name__``).

    ``exports``: submodule path (absolute, or relative to ``package`` when it
    starts with '.') -> names it provides.  Put the three results in the
    package's namespace; ``from package import Name`` then imports only the
    submodule of ``Name``."""
    where = {}
    for module, names in exports.items():
        for name in names:
            where[name] = importlib.util.resolve_name(module, package) \
                if module.startswith(".") else module
    names = list(where)

    def __getattr__(name):
        try:
            module = where[name]
        except KeyError:
            raise AttributeError(f"module {package!r} has no attribute {name!r}") from None
        value = getattr(importlib.import_module(module), name)
        setattr(importlib.import_module(package), name, value)     # next time: no lookup
        return value

    def __dir__():
        return sorted(set(names) | set(vars(importlib.import_module(package))))

    return __getattr__, __dir__, names
