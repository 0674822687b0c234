"""What the larger box shows (issue 10): the committed nine-robot sweeps of the 4x4 and the 5x5
box side by side, for the section "Gathering() at box 5" of ``results/REPORT.md``.

* :func:`compare_sweeps`: per property, the configurations violating it in each sweep; the
  properties and the rules that only the larger box reaches; the smallest violating
  configuration of each property among those that do not fit the smaller box; and a
  consistency check: a configuration of the smaller box is also one of the larger (same key,
  same model and options), so its verdict and violated properties must be the same in both.
* :func:`larger_box_section`: the Markdown of that comparison.

"Smallest" ranks the violating configurations by the states their exploration reached, then by
their key: the shortest explorations give the traces easiest to read.
"""

from __future__ import annotations

import re
from pathlib import Path

from ..claims.dispatch import mer_side as dispatch_mer_side
from ..modelcheck.sweep import PROPS, read_done
from ..paper.configuration import parse_config

SWEEP_FILE = "algorithm-gathering-n9-b{box}-async.jsonl"


def sweep_file(checker_dir: Path, box: int) -> Path | None:
    """The committed nine-robot sweep of ``box`` (plain or gzipped), or None."""
    for name in (SWEEP_FILE.format(box=box), SWEEP_FILE.format(box=box) + ".gz"):
        if (checker_dir / name).exists():
            return checker_dir / name
    return None


def mer_side(config: str) -> int:
    """The side of the smallest square box holding the configuration (given by its key)."""
    return dispatch_mer_side(parse_config(config))


def _violated(line: dict) -> set[str]:
    return set(line.get("violations") or {})


def compare_sweeps(small: dict[str, dict], large: dict[str, dict], small_box: int) -> dict:
    """The comparison of two sweeps (``config key -> line``, as :func:`read_done` gives),
    ``small`` made at box ``small_box`` (see the module docstring)."""
    props = {}
    for p in PROPS:
        in_small = sorted(k for k, ln in small.items() if p in _violated(ln))
        in_large = [k for k, ln in large.items() if p in _violated(ln)]
        beyond = [k for k in in_large if mer_side(k) > small_box]
        smallest = min(beyond, key=lambda k: (large[k].get("states", 0), k)) if beyond else None
        props[p] = {"small": len(in_small), "large": len(in_large), "beyond": len(beyond), "smallest_beyond": smallest,
                    "states": large[smallest].get("states") if smallest else None,
                    "class": large[smallest].get("class") if smallest else None}
    rules_small = {r for ln in small.values() for r, c in (ln.get("rules") or {}).items() if c}
    rules_large: dict[str, int] = {}
    for ln in large.values():
        for r, c in (ln.get("rules") or {}).items():
            if c:
                rules_large[r] = rules_large.get(r, 0) + 1
    common = [k for k in small if k in large]
    differ = sorted(k for k in common
                    if (small[k]["verdict"], _violated(small[k])) != (large[k]["verdict"], _violated(large[k])))
    return {
        "small_configurations": len(small),
        "large_configurations": len(large),
        "properties": props,
        "new_properties": [p for p in PROPS if props[p]["large"] and not props[p]["small"]],
        "new_rules": {r: n for r, n in sorted(rules_large.items()) if r not in rules_small},
        "common": len(common),
        "disagree": differ,
    }


def larger_box_section(results_dir: Path | str = "results", small_box: int = 4, large_box: int = 5,
                       total: int | None = None) -> list[str]:
    """The REPORT section comparing the committed sweeps (empty when either is missing).
    ``total``: the number of initial configurations of the larger box, to say whether its sweep
    is complete (read from its table when not given)."""
    checker = Path(results_dir) / "checker"
    fs, fl = sweep_file(checker, small_box), sweep_file(checker, large_box)
    if fs is None or fl is None:
        return []
    small, large = read_done(str(fs)), read_done(str(fl))
    cmp = compare_sweeps(small, large, small_box)
    if total is None:
        md = fl.with_name(fl.name.split(".jsonl")[0] + ".md")
        m = re.search(r"(\d+) initial configurations", md.read_text(encoding="utf-8")) if md.exists() else None
        total = int(m.group(1)) if m else None
    done = cmp["large_configurations"]
    extent = ("complete" if total is not None and done >= total else
              f"PARTIAL: {done} of {total if total is not None else '?'} configurations")
    out = [f"## Gathering() at box {large_box}", ""]
    out.append(f"The nine-robot sweeps of the {small_box}x{small_box} box ({cmp['small_configurations']} initial "
               f"configurations, `checker/{fs.name}`) and of the {large_box}x{large_box} box (`checker/{fl.name}`, "
               f"{extent}), model `gathering` with its defaults, ASYNC. Each configuration is checked for the four "
               f"properties of Theorem 3 (gathering, optimality, never-U, no multiplicity off the target); the claims of "
               f"Lemmas 25-41 are checked by `verify lemma N` at the bounds of their records above.")
    out.append("")
    out.append(f"| property | violating at box {small_box} | violating at box {large_box} | of which not fitting "
               f"box {small_box} | smallest of those (states reached) |")
    out.append("|---|---|---|---|---|")
    for p, row in cmp["properties"].items():
        ex = f"`{row['smallest_beyond']}` ({row['class']}, {row['states']})" if row["smallest_beyond"] else "none"
        out.append(f"| {p} | {row['small']} | {row['large']} | {row['beyond']} | {ex} |")
    out.append("")
    if cmp["new_properties"]:
        out.append("New at box %d: %s is violated, which no configuration of the %dx%d box violates "
                   "(reproduce: `verify run CONFIG`, with CONFIG from the table)."
                   % (large_box, ", ".join(f"**{p}**" for p in cmp["new_properties"]), small_box, small_box))
    else:
        out.append(f"No property is violated at box {large_box} that is not already violated at box {small_box}.")
    out.append("")
    if cmp["new_rules"]:
        out.append(f"Rules of `models/gathering.py` that fire at box {large_box} and never at box {small_box} "
                   f"(configurations in which they fire): "
                   + ", ".join(f"`{r}` ({n})" for r, n in cmp["new_rules"].items()) + ".")
    else:
        out.append(f"No rule fires at box {large_box} that does not fire at box {small_box}.")
    out.append("")
    if cmp["disagree"]:
        out.append(f"**Inconsistent**: {len(cmp['disagree'])} of the {cmp['common']} configurations in both sweeps "
                   f"have different verdicts, e.g. `{cmp['disagree'][0]}`.")
    else:
        out.append(f"Consistency: the {cmp['common']} configurations in both sweeps have the same verdict and the same "
                   f"violated properties in each.")
    out.append("")
    return out
