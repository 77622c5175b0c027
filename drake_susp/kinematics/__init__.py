"""drake_susp.kinematics."""
