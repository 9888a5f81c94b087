"""M²-Occ Serve: the REST + gRPC inference service (depends on ``model.predictor`` only)."""
