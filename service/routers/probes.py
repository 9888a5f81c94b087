"""Liveness, readiness and Prometheus metrics (open: orchestrators need no token)."""

from __future__ import annotations

from fastapi import APIRouter, Request
from fastapi.responses import JSONResponse, Response

from m2occ.service.routers.common import engine_of
from m2occ.service.schemas import HealthJSON

router = APIRouter(tags=["probes"])
PROMETHEUS = "text/plain; version=0.0.4; charset=utf-8"


@router.get("/healthz", summary="Liveness: the process answers (also while an inference runs)", response_model=HealthJSON)
async def healthz(request: Request) -> Response:
    return JSONResponse({"status": "ok", **engine_of(request).health()})


@router.get("/readyz", summary="Readiness: the model is loaded and warmed up", response_model=HealthJSON,
            responses={503: {"model": HealthJSON, "description": "not ready yet (loading) or shutting down"}})
async def readyz(request: Request) -> Response:
    engine = engine_of(request)
    return JSONResponse({"ready": engine.ready, **engine.health()}, status_code=200 if engine.ready else 503)


@router.get("/metrics", summary="Prometheus metrics (text exposition format)", response_class=Response,
            responses={200: {"description": "Prometheus text format 0.0.4",
                             "content": {PROMETHEUS: {"schema": {"type": "string"}}}}})
async def metrics(request: Request) -> Response:
    return Response(engine_of(request).metrics.render(), media_type=PROMETHEUS)
