"""verifier.modelcheck (see verifier/__init__.py)."""
