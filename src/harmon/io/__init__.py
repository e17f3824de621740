"""Reading and writing Harmon's files."""
