"""verifier.claims (see verifier/__init__.py)."""
