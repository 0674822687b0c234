"""minmax-verify: mechanical checks of "Min-Max Gathering on Infinite Grid"."""

__version__ = "0.1.0"
