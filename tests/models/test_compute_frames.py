"""The models' all-frames Compute (``compute_frames``) against Compute frame by frame.

The checker's Oracle asks a model for the 8 frames of a view at once when the model offers
it; that is only a speed-up if every decision (move, target, class, phase, rule, note and the
extras) is the one Compute returns on the snapshot of that frame.  Checked here on seeded
random configurations, with multiplicities, and on symmetric ones, where several symmetries
give the canonical form and the choice among them matters."""

import random

import pytest

from models.base import Snapshot
from models.gathering import canonical_cells, canonical_cells_all
from models.registry import load_model
from verifier.modelcheck.engine import MATS, relative_view
from verifier.paper.grid import SYMMETRIES


def _random_counts(rng: random.Random, box: int, robots: int) -> dict:
    cells = [(x, y) for x in range(box) for y in range(box)]
    counts: dict = {}
    for _ in range(robots):
        v = rng.choice(cells)
        counts[v] = counts.get(v, 0) + 1
    return counts


SYMMETRIC = [
    {(0, 0): 1, (0, 2): 1, (2, 0): 1, (2, 2): 1, (1, 1): 1, (0, 1): 1, (1, 0): 1, (2, 1): 1, (1, 2): 1},  # 3x3 square
    {(x, 0): 1 for x in range(9)},  # a line
    {(0, 0): 1, (1, 0): 1, (3, 0): 1, (4, 0): 1, (2, 1): 2, (2, 3): 1, (0, 4): 1, (4, 4): 1, (2, 4): 1},  # one axis
    {(0, 0): 1, (1, 1): 1, (2, 2): 1, (3, 3): 1, (0, 3): 2, (3, 0): 2, (1, 2): 1},  # diagonals
]


def _configurations():
    rng = random.Random(20261216)
    out = list(SYMMETRIC)
    for _ in range(60):
        out.append(_random_counts(rng, rng.choice((4, 5)), rng.choice((9, 10, 11))))
    return out


@pytest.mark.parametrize("model_name", ["gathering", "gathering-repaired"])
def test_compute_frames_is_compute_in_every_frame(model_name):
    fast, plain = load_model(model_name, {}), load_model(model_name, {})
    checked = 0
    for counts in _configurations():
        for v in counts:
            rel = relative_view(counts, v)
            frames = fast.compute_frames(rel, MATS)
            for f, (a, b, c, d) in enumerate(MATS):
                snap = Snapshot(frozenset((a * x + b * y, c * x + d * y, lam) for x, y, lam in rel))
                assert frames[f] == plain.compute(snap), (model_name, counts, v, f)
                checked += 1
    assert checked > 4000


def test_canonical_cells_all_lists_every_minimising_symmetry():
    for counts in _configurations():
        cells = [(x, y, 1 if c == 1 else 2) for (x, y), c in counts.items()]
        found, key = canonical_cells_all(cells)
        g0, t0, key0 = canonical_cells(cells)
        assert key == key0 and found[0] == (g0, t0)
        # brute force: the images of the cells under every symmetry, translated to the origin
        images = {}
        for g in SYMMETRIES:
            pts = [(*g((x, y)), lam) for x, y, lam in cells]
            mx, my = min(p[0] for p in pts), min(p[1] for p in pts)
            images[g] = (tuple(sorted((x - mx, y - my, lam) for x, y, lam in pts)), (-mx, -my))
        least = min(img for img, _ in images.values())
        assert key == least
        assert [g for g, _ in found] == [g for g in SYMMETRIES if images[g][0] == least]
        assert all(t == images[g][1] for g, t in found)
    # the 3x3 square: all 8 symmetries fix it
    assert len(canonical_cells_all([(x, y, 1) for x in range(3) for y in range(3)])[0]) == 8
