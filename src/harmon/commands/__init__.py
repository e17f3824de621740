"""CLI commands: each module turns options into one library call and prints the outcome."""
