"""The package's old import name, kept for one release: `import study` and `python -m study`
still work, and give the very modules of `triwheel_study` (not copies of them), so classes,
`isinstance` checks and pickled references agree whichever name a script uses.

Why the rename: `study` is a generic name that another package or a researcher's own
`study.py` can shadow in the same environment; `triwheel_study` cannot be mistaken.
Scheduled for removal in the release after 0.3.
"""

import importlib
import importlib.abc
import importlib.util
import sys
import warnings

import triwheel_study as _new

_OLD, _NEW = __name__, _new.__name__


class _Alias(importlib.abc.MetaPathFinder, importlib.abc.Loader):
    """`study.X` -> the module `triwheel_study.X` itself."""

    def find_spec(self, fullname, path=None, target=None):
        if fullname.startswith(_OLD + ".") and fullname != _OLD + ".__main__":
            return importlib.util.spec_from_loader(fullname, self)
        return None

    def create_module(self, spec):
        return importlib.import_module(_NEW + spec.name[len(_OLD) :])

    def exec_module(self, module):
        pass  # already executed under its own name


if not any(isinstance(f, _Alias) for f in sys.meta_path):
    sys.meta_path.insert(0, _Alias())
warnings.warn(
    "the package `study` is now `triwheel_study` (import triwheel_study, python -m triwheel_study); "
    "the old name goes in the next release",
    DeprecationWarning,
    stacklevel=2,
)
sys.modules[_OLD] = _new
