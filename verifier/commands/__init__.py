"""One module per group of ``verify`` subcommands."""
