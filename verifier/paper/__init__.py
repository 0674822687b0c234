"""verifier.paper (see verifier/__init__.py)."""
