"""SDFormat models generated from the hardpoint data files (package data)."""
