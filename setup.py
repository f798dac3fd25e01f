"""The optional compiled kernel of ``rotations.batch.multiply``.

Everything else about the package is in ``pyproject.toml``.  The kernel
(``src/rotations/_chamilton.c``, one pass over the rows in C, Python's
headers only) is ``optional``: without a C compiler the install still
succeeds and ``batch.multiply`` uses its NumPy path
(``rotations.batch.KERNEL`` says which one is in use).
"""

from setuptools import Extension, setup

setup(
    ext_modules=[
        Extension("rotations._chamilton", ["src/rotations/_chamilton.c"], optional=True),
    ],
)
