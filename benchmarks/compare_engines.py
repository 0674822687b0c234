"""Two sweeps of the same box compared configuration by configuration (issue 10).

    python benchmarks/compare_engines.py REFERENCE.jsonl FAST.jsonl [--out FILE.md]

Each file is what ``verify algorithm --out`` writes (gzipped when the name ends in ``.gz``).
Two lines agree when they have the same class, the same verdict and the same violated
properties with the same kinds.  Writes a Markdown summary (to FILE.md, or prints it): how many
configurations agree, the disagreements, and the states and seconds summed over each file (the
engines count different states: the reference's carry travel counters).  Exit status 1 when a
configuration differs or is missing from one file.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from verifier.modelcheck.sweep import read_done  # noqa: E402


def outcome(line: dict) -> tuple:
    viol = {p: tuple(sorted(k if isinstance(k, list) else [k])) for p, k in line.get("violations", {}).items()}
    return line.get("class"), line.get("verdict"), tuple(sorted(viol.items()))


def compare(ref: dict, fast: dict) -> dict:
    keys = sorted(set(ref) | set(fast))
    missing = [k for k in keys if k not in ref or k not in fast]
    differ = [k for k in keys if k in ref and k in fast and outcome(ref[k]) != outcome(fast[k])]
    return {
        "configurations": len(keys),
        "agree": len(keys) - len(missing) - len(differ),
        "differ": differ,
        "missing": missing,
        "states": {"reference": sum(x.get("states", 0) for x in ref.values()),
                   "fast": sum(x.get("states", 0) for x in fast.values())},
        "seconds": {"reference": round(sum(x.get("seconds", 0) for x in ref.values()), 1),
                    "fast": round(sum(x.get("seconds", 0) for x in fast.values()), 1)},
    }


def render(res: dict, ref_path: str, fast_path: str, ref: dict, fast: dict) -> str:
    s, t = res["states"], res["seconds"]
    lines = [
        "# The two engines, configuration by configuration",
        "",
        f"`python benchmarks/compare_engines.py {ref_path} {fast_path}`",
        "",
        f"{res['agree']} of {res['configurations']} configurations agree (same class, verdict, violated properties "
        f"and kinds); {len(res['differ'])} differ, {len(res['missing'])} are missing from one file.",
        "",
        "| engine | states | seconds (sum over configurations) |",
        "|---|---|---|",
        f"| reference | {s['reference']} | {t['reference']} |",
        f"| fast | {s['fast']} | {t['fast']} |",
        "",
        "The reference's states carry travel counters, the fast engine's do not (see "
        "`verifier/modelcheck/fast/checker.py`).",
    ]
    if res["differ"]:
        lines += ["", "## Disagreements", ""]
        for k in res["differ"]:
            lines.append(f"- `{k}`: reference {outcome(ref[k])}, fast {outcome(fast[k])}")
    if res["missing"]:
        lines += ["", "## Missing", ""] + [f"- `{k}`" for k in res["missing"]]
    return "\n".join(lines) + "\n"


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("reference")
    ap.add_argument("fast")
    ap.add_argument("--out", default=None)
    a = ap.parse_args()
    ref, fast = read_done(a.reference), read_done(a.fast)
    res = compare(ref, fast)
    text = render(res, a.reference, a.fast, ref, fast)
    if a.out:
        Path(a.out).write_text(text, encoding="utf-8")
    print(text)
    sys.exit(1 if res["differ"] or res["missing"] else 0)


if __name__ == "__main__":
    main()
