"""M²-Occ Serve: the REST + gRPC inference service (depends on ``m2occ.model.predictor`` only).

``SERVER_NAME`` / ``SERVER_VERSION`` are what both front ends report (OpenAPI, OIP server metadata); they
live here, in the package's leaf, so that no front end imports another to learn its own name.
"""

SERVER_NAME = "m2occ-serve"
SERVER_VERSION = "0.1.0"
