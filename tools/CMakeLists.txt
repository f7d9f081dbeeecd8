# Host programs.
