"""cvc5 in a process of its own: ``python -m verifier.claims.smt.cvc5_worker MEMORY_MB``.

Reads one JSON request per line on stdin and answers one JSON line on stdout:

* ``{"op": "script", "text": SMT-LIB}`` -- ``(set-logic ..)`` first, then declarations,
  assertions, ``(push 1)``, ``(pop 1)``;
* ``{"op": "check", "ms": N}`` -- check-sat with cvc5's ``tlimit-per`` = N ms (0: no limit):
  ``{"status": "sat" | "unsat" | "unknown", "reason": ...}``;
* ``{"op": "values", "names": [...]}`` -- the model's value of the named Boolean constants;
* ``{"op": "quit"}``.

The process limits its own address space to MEMORY_MB (``RLIMIT_AS``; 0: no limit) before
loading cvc5, and ignores SIGINT (the parent ends it on Ctrl-C).  Running out of memory answers
``{"memory_error": true}``.  See :class:`verifier.claims.smt.backends.Cvc5Backend`.
"""

from __future__ import annotations

import json
import resource
import signal
import sys


def _limit_memory(mb: int) -> None:
    if mb > 0:
        limit = mb * 2**20
        soft, hard = resource.getrlimit(resource.RLIMIT_AS)
        if hard != resource.RLIM_INFINITY:
            limit = min(limit, hard)
        resource.setrlimit(resource.RLIMIT_AS, (limit, hard))


def main(argv: list[str]) -> int:
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    mb = int(argv[1]) if len(argv) > 1 else 0
    out = sys.stdout

    def reply(obj):
        out.write(json.dumps(obj) + "\n")
        out.flush()

    try:
        _limit_memory(mb)
        import cvc5

        tm = cvc5.TermManager()
        solver = cvc5.Solver(tm)
        solver.setOption("produce-models", "true")
        solver.setOption("incremental", "true")
        symbols = cvc5.SymbolManager(tm)
    except MemoryError:
        reply({"memory_error": True})
        return 1
    except Exception as exc:  # e.g. cvc5 missing; a library that cannot be mapped: no address space left
        msg = f"{type(exc).__name__}: {exc}"
        if "failed to map segment" in msg or "Cannot allocate memory" in msg:
            reply({"memory_error": True})
        else:
            reply({"error": msg})
        return 1
    reply({"ready": True})
    for line in sys.stdin:
        try:
            req = json.loads(line)
            op = req.get("op")
            if op == "quit":
                return 0
            if op == "script":
                parser = cvc5.InputParser(solver, symbols)
                parser.setStringInput(cvc5.InputLanguage.SMT_LIB_2_6, req["text"], "query")
                while True:
                    cmd = parser.nextCommand()
                    if cmd.isNull():
                        break
                    cmd.invoke(solver, symbols)
                reply({"ok": True})
            elif op == "check":
                solver.setOption("tlimit-per", str(int(req.get("ms", 0))))
                res = solver.checkSat()
                if res.isSat():
                    reply({"status": "sat"})
                elif res.isUnsat():
                    reply({"status": "unsat"})
                else:
                    reply({"status": "unknown", "reason": str(res.getUnknownExplanation())})
            elif op == "values":
                terms = {str(t): t for t in symbols.getDeclaredTerms()}
                vals = {}
                for n in req["names"]:
                    t = terms.get(n)
                    vals[n] = bool(t is not None and solver.getValue(t).getBooleanValue())
                reply({"values": vals})
            else:
                reply({"error": f"unknown request {op!r}"})
        except MemoryError:
            reply({"memory_error": True})
            return 1
        except Exception as exc:
            msg = f"{type(exc).__name__}: {exc}"
            if "bad_alloc" in msg or "memory" in msg.lower():
                reply({"memory_error": True})
                return 1
            reply({"error": msg})
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
