"""Shared fixtures of the unit tests."""

from __future__ import annotations

import os

import pytest

from rotations import batch


@pytest.fixture(params=["C", "NumPy"])
def each_kernel(request, monkeypatch):
    """Run a test once with each implementation of ``batch.multiply``.

    "C" is the optional compiled kernel (``rotations._chamilton``): where it
    is not built the test is skipped, or fails if ``ROTATIONS_REQUIRE_KERNEL=1``
    (as in CI, whose machines have a C compiler).
    """
    if request.param == "C" and batch._chamilton is None:
        message = ("the compiled kernel rotations._chamilton is not built "
                   "(no C compiler at install time?): run `make setup` again")
        if os.environ.get("ROTATIONS_REQUIRE_KERNEL") == "1":
            pytest.fail(message)
        pytest.skip(message)
    monkeypatch.setattr(batch, "KERNEL", request.param)
    return request.param
