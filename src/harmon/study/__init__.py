"""The paper's human study as a kit: make a study, serve it to raters, score their answers."""
