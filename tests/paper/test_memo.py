"""verifier.paper.memo.trim_oldest: a full memo forgets its oldest entries, not all of them."""

from __future__ import annotations

from verifier.paper.memo import trim_oldest


def test_the_newest_entries_are_kept_in_order():
    memo = {i: i * i for i in range(10)}
    memo[3] = 0  # re-assigning keeps the first insertion's place
    trim_oldest(memo, 4)
    assert list(memo.items()) == [(6, 36), (7, 49), (8, 64), (9, 81)]


def test_a_memo_within_the_bound_is_left_alone_and_keep_0_empties_it():
    memo = {"a": 1, "b": 2}
    trim_oldest(memo, 2)
    assert memo == {"a": 1, "b": 2}
    trim_oldest(memo, 0)
    assert memo == {}
    trim_oldest(memo, -3)
    assert memo == {}
