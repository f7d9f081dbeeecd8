# hal/host: binds the firmware to plant_sim.
