# plant_sim (issue 2): filled in by the plant work.
