from harmon.cli import entry

entry()
