# M²-Occ Serve, CPU image. Build from the repository root:
#   docker build -f deploy/Dockerfile -t m2occ-serve:0.1.0 .
# Multi-stage: wheels are built in the first stage; the runtime stage has only what the service needs
# (no compilers, no tests), runs as a non-root user, and carries the shipped model inside the package.
FROM python:3.11-slim AS build
WORKDIR /src
COPY pyproject.toml README.md ./
COPY model ./model
COPY service ./service
COPY proto ./proto
COPY clients/python ./clients/python
COPY clients/monitor ./clients/monitor
RUN pip install --no-cache-dir --upgrade pip wheel \
 && pip wheel --no-cache-dir --wheel-dir /wheels ./proto ./clients/python ./clients/monitor \
 && pip wheel --no-cache-dir --wheel-dir /wheels --no-deps .

FROM python:3.11-slim AS runtime
ENV PYTHONDONTWRITEBYTECODE=1 PYTHONUNBUFFERED=1 \
    M2OCC_HOST=0.0.0.0 M2OCC_HTTP_PORT=8080 M2OCC_GRPC_PORT=50051
# CPU-only torch wheels keep the image small; the GPU variant (deploy/README.md) uses the CUDA wheels instead.
RUN pip install --no-cache-dir --index-url https://download.pytorch.org/whl/cpu torch==2.15.0 torchvision==0.29.2
COPY --from=build /wheels /wheels
RUN pip install --no-cache-dir /wheels/*.whl && rm -rf /wheels \
 && useradd --create-home --uid 10001 m2occ
USER 10001
WORKDIR /home/m2occ
EXPOSE 8080 50051
HEALTHCHECK --interval=15s --timeout=3s --start-period=60s --retries=3 \
  CMD python -c "import urllib.request,sys; sys.exit(0 if urllib.request.urlopen('http://127.0.0.1:8080/healthz', timeout=2).status == 200 else 1)"
ENTRYPOINT ["m2occ"]
CMD ["serve"]
