"""Bounded memo tables that forget their oldest half instead of everything.

The checker's and the model's memos (canonical forms, Look outcomes, plans, U tests) are
plain dicts bounded in size.  Emptying one when it is full makes the next configurations of a
sweep recompute everything they share with the previous ones (neighbouring initial
configurations reach many of the same configurations); dropping the oldest entries (a dict
keeps insertion order) keeps the most recent half warm at the same bound.  A memo holds
values that are pure functions of their keys, so what is dropped changes no result.
"""

from __future__ import annotations

from itertools import islice


def trim_oldest(memo: dict, keep: int) -> None:
    """Remove the oldest entries of ``memo`` (insertion order) until at most ``keep`` remain."""
    drop = len(memo) - max(0, keep)
    if drop <= 0:
        return
    if drop >= len(memo):
        memo.clear()
        return
    for key in list(islice(memo, drop)):
        del memo[key]
