"""Shared pytest configuration of the course's tests."""

from __future__ import annotations

from hypothesis import settings

# The machines running the tests are shared and noisy: a property test is
# judged on its assertions, never on how long one example took.
settings.register_profile("course", deadline=None)
settings.load_profile("course")
