"""M²-Occ Serve's wire contract: ``v1`` (generated from occupancy.proto), ``oip`` (the Open Inference Protocol v2),
``codec`` (the grid encodings), ``vocab`` (encodings, statuses, cameras, classes), ``keys`` (the Zenoh key space)
and ``errors`` (``UsageError``, the base of every error a user can fix)."""
