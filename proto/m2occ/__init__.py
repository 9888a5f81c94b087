"""M²-Occ Serve wire format: ``m2occ.v1`` (generated from occupancy.proto) and ``m2occ.codec``."""
