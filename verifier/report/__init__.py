"""verifier.report (see verifier/__init__.py)."""
