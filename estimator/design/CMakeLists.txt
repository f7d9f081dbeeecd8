# afodrive-design (issue 4): filled in by the design-tool work.
