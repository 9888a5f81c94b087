"""M²-Occ network, data, training and evaluation (no service code)."""
