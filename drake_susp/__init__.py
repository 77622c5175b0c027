"""drake-susp: vehicle suspension models on Drake MultibodyPlant."""
