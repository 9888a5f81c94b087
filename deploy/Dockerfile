# M²-Occ Serve, CPU image. Build from the repository root:
#   docker build -f deploy/Dockerfile -t m2occ-serve:0.1.0 .
# Offline or behind a mirror, only the two build arguments change (scripts/image_check.sh builds and checks it so):
#   BASE         a Debian bookworm image with Python 3.11 and its venv module (default: the slim Python image;
#                scripts/image_check.sh makes one with debootstrap where no registry answers)
#   TORCH_INDEX  where torch and torchvision come from (default: the CPU wheel index; PyPI's default index has the
#                CUDA wheels, which also run on CPU and make the image ~4 GB larger)
# The versions are requirements.lock's (pip constraints), as scripts/setup.sh installs them.
# Multi-stage: wheels are built in the first stage; the runtime stage has only what the service needs
# (no compilers, no tests), runs as a non-root user, and carries the shipped model inside the package.
# Everything lives in a venv at /opt/venv: the same on both bases (Debian's own Python refuses system-wide pip).
# pip's downloads are kept in a build cache (RUN --mount=type=cache; BuildKit and podman/buildah), not in a layer.
# Behind a TLS-inspecting proxy, give pip the proxy's CA bundle as a build secret (never stored in the image):
#   docker build --secret id=pip_cert,src=/etc/ssl/certs/ca-certificates.crt ...
ARG BASE=python:3.11-slim
ARG TORCH_INDEX=https://download.pytorch.org/whl/cpu

FROM ${BASE} AS build
RUN python3 -m venv /opt/venv
ENV PATH=/opt/venv/bin:$PATH
WORKDIR /src
COPY pyproject.toml README.md LICENSE NOTICE ./
COPY model ./model
COPY service ./service
COPY proto ./proto
COPY common ./common
COPY clients/python ./clients/python
COPY clients/monitor ./clients/monitor
COPY scripts/build_ort_ops.sh ./scripts/build_ort_ops.sh
# ONNX Runtime's kernels of ours (DCNv2, 3-D and wide 3x3 convolutions: model/inference/ort_ops), compiled here and
# carried in the wheel; where no compiler can be installed the image still builds, and ONNX Runtime serves its own.
RUN { apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends \
        g++ ca-certificates >/dev/null && bash scripts/build_ort_ops.sh; } \
 || echo "image: the ONNX Runtime custom ops did not build; ONNX Runtime's own ops serve" >&2
RUN --mount=type=cache,target=/root/.cache/pip --mount=type=secret,id=pip_cert \
    if [ -s /run/secrets/pip_cert ]; then export PIP_CERT=/run/secrets/pip_cert; fi \
 && pip install --upgrade pip wheel \
 && pip wheel --wheel-dir /wheels --no-deps ./proto ./common ./clients/python ./clients/monitor . \
 && ls /wheels/m2occ-0.1.0-*.whl

FROM ${BASE} AS runtime
ARG TORCH_INDEX
ENV PYTHONDONTWRITEBYTECODE=1 PYTHONUNBUFFERED=1 PATH=/opt/venv/bin:$PATH \
    M2OCC_HOST=0.0.0.0 M2OCC_HTTP_PORT=8080 M2OCC_GRPC_PORT=50051 \
    M2OCC_CACHE_DIR=/cache
RUN python3 -m venv /opt/venv
COPY requirements.lock /opt/requirements.lock
# torch first, from its own index (the lock's versions): the wheels' other dependencies then come from the default
# index (PyPI).
RUN --mount=type=cache,target=/root/.cache/pip --mount=type=secret,id=pip_cert \
    if [ -s /run/secrets/pip_cert ]; then export PIP_CERT=/run/secrets/pip_cert; fi \
 && pip install --index-url "${TORCH_INDEX}" -c /opt/requirements.lock torch torchvision
COPY --from=build /wheels /wheels
# The user exists before its cache folder: /cache is the one writable place the service needs (auto's measured
# choice, exported graphs, OpenVINO's compiled models); mount a volume there to keep it across restarts.
RUN --mount=type=cache,target=/root/.cache/pip --mount=type=secret,id=pip_cert \
    if [ -s /run/secrets/pip_cert ]; then export PIP_CERT=/run/secrets/pip_cert; fi \
 && pip install -c /opt/requirements.lock /wheels/*.whl && rm -rf /wheels \
 && useradd --create-home --uid 10001 m2occ \
 && mkdir -p /cache && chown 10001:10001 /cache \
 && m2occ --help > /dev/null
# The shipped model's fp32 stage graphs, exported once here (read-only beside the checkpoint, keyed by the weights
# and the code): a first start reads them instead of exporting them (model.inference.autoselect.cached_graphs).
RUN m2occ export --stages
USER 10001
WORKDIR /home/m2occ
EXPOSE 8080 50051
# liveness on the port the service listens on (M2OCC_HTTP_PORT may be changed at run time)
HEALTHCHECK --interval=15s --timeout=3s --start-period=60s --retries=3 \
  CMD python -c "import os,sys,urllib.request as u; p=os.environ.get('M2OCC_HTTP_PORT','8080'); sys.exit(0 if u.urlopen(f'http://127.0.0.1:{p}/healthz', timeout=2).status == 200 else 1)"
ENTRYPOINT ["m2occ"]
CMD ["serve"]
