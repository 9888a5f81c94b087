"""REST routers, one per area: ``occupancy`` (our /v1 API), ``probes`` (health, readiness, metrics), ``oip`` (/v2)."""
