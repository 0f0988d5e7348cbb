# Command-line integration tests: run the real `porter` binary on the shipped scenes.
