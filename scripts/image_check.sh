#!/usr/bin/env bash
# Build deploy/Dockerfile with podman and check the image for real (README, "Running several instances"). Not part of the test suite.
#
#   bash scripts/image_check.sh            # build (cached layers and pip downloads are reused) and check
#   M2OCC_IMAGE_CLEAN=1 bash scripts/image_check.sh   # also remove the image at the end
#
# 1. Installs what it needs where missing (root: Debian's podman, runc, debootstrap; the repo's .venv through
#    scripts/setup.sh, for the host side of the comparisons).
# 2. The base: the slim Python image where a registry answers; else a Debian bookworm root file system with
#    Python 3.11 made by debootstrap from the host's Debian mirror, imported as localhost/m2occ-base:bookworm
#    (cached as a tarball in ~/.cache/m2occ-image). torch from the CPU wheel index where it answers, else PyPI.
#    Those two build arguments are all that differs from a user's `docker build` (deploy/Dockerfile).
# 3. Serve: the container (uid 10001, read-only root, a writable /cache volume, a tmpfs /tmp) answers /readyz
#    (time to ready on a first start, empty cache), a real predict (the nuScenes sample, CAM_BACK missing: 200,
#    CAM_BACK reconstructed), names in /v1/model the runtime and precision the host picks on this CPU (or, where
#    auto's timings are a near tie, one within 15 % of the other's best on both sides),
#    passes its HEALTHCHECK, and exits 0 on SIGTERM.
# 4. Score: `score` over a small synthetic benchmark split into a mounted folder is killed once mid-run, resumes,
#    and `score-merge` writes results.json there; IoU / mIoU equal the host's on the same split (to 0.01).
# 5. Reports the image's size and its layers. Containers are removed on exit; every step is bounded in time.
# Everything runs on 127.0.0.1 (host network, the service bound to loopback); Zenoh listens on loopback only.
set -euo pipefail
cd "$(dirname "$0")/.."
REPO=$PWD
TAG=${M2OCC_IMAGE_TAG:-localhost/m2occ-serve:check}
CACHE=${M2OCC_IMAGE_CACHE:-$HOME/.cache/m2occ-image}
WORK=$(mktemp -d /tmp/m2occ-image.XXXXXX)
SAMPLE="$REPO/../shared/data/nuscenes-sample/scene-0061_ca9a282c_mmdet3d-demo"
PY="$REPO/.venv/bin/python"
START=$SECONDS
say() { printf '[image_check %4ds] %s\n' "$((SECONDS - START))" "$*"; }
fail() { say "FAILED: $*"; exit 1; }

# ---- 1. tools ------------------------------------------------------------------------------------------------
NEED=()
for tool in podman runc debootstrap; do command -v "$tool" >/dev/null 2>&1 || NEED+=("$tool"); done
if [ ${#NEED[@]} -gt 0 ]; then
  [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null || fail "needs ${NEED[*]} (Debian: apt-get install ${NEED[*]})"
  say "installing ${NEED[*]}"
  apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${NEED[@]}" >/dev/null
fi
[ -x "$PY" ] || bash scripts/setup.sh
# No systemd here: cgroupfs and a file event log. Overlay storage where the kernel has it, else vfs (slow, big).
PODMAN=(podman --runtime runc --cgroup-manager=cgroupfs --events-backend=file)
# Limits the container may have where the host lacks CAP_SYS_RESOURCE (a sandboxed VM: podman's defaults, and even
# the host's own values, are refused by runc's prlimit; lower ones are not), and no healthcheck timer (podman
# schedules those with systemd, absent here); the check runs the HEALTHCHECK itself.
RUN=(run --ulimit nofile=16384:16384 --ulimit nproc=8192:8192)
if ! grep -qw overlay /proc/filesystems; then PODMAN+=(--storage-driver=vfs); fi
CONTAINERS=()
cleanup() {
  for c in "${CONTAINERS[@]}"; do "${PODMAN[@]}" rm -f -t 5 "$c" >/dev/null 2>&1 || true; done
  [ -n "${HOST_PID:-}" ] && kill "$HOST_PID" 2>/dev/null || true
  if [ "${M2OCC_IMAGE_CLEAN:-0}" = 1 ]; then "${PODMAN[@]}" rmi -f "$TAG" >/dev/null 2>&1 || true; fi
  rm -rf "$WORK"
}
trap cleanup EXIT
free_port() { "$PY" -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'; }
wait_http() {  # url seconds: until it answers 200; prints the seconds it took
  local t0=$SECONDS
  while [ $((SECONDS - t0)) -lt "$2" ]; do
    if curl -fsS -m 2 -o /dev/null "$1" 2>/dev/null; then echo $((SECONDS - t0)); return 0; fi
    sleep 0.5
  done
  return 1
}

# ---- 2. base and build ----------------------------------------------------------------------------------------
if timeout 60 "${PODMAN[@]}" pull -q docker.io/library/python:3.11-slim >/dev/null 2>&1; then
  BASE=docker.io/library/python:3.11-slim
else
  BASE=localhost/m2occ-base:bookworm
  if ! "${PODMAN[@]}" image exists "$BASE"; then
    mkdir -p "$CACHE"
    if [ ! -s "$CACHE/bookworm-python3.11.tar" ]; then
      MIRROR=$(sed -n 's/^URIs: *//p' /etc/apt/sources.list.d/debian.sources 2>/dev/null | head -n1)
      say "no registry answers: a bookworm base with Python 3.11 by debootstrap from ${MIRROR:=http://deb.debian.org/debian}"
      timeout 900 debootstrap --variant=minbase --include=python3,python3-venv,ca-certificates bookworm \
        "$WORK/rootfs" "$MIRROR" >"$WORK/debootstrap.log" 2>&1 || { tail -20 "$WORK/debootstrap.log"; fail "debootstrap"; }
      rm -rf "$WORK/rootfs/var/cache/apt/archives/"*.deb "$WORK/rootfs/var/lib/apt/lists/"*
      tar -C "$WORK/rootfs" -cf "$CACHE/bookworm-python3.11.tar" .
      rm -rf "$WORK/rootfs"
    fi
    "${PODMAN[@]}" import -q --change 'CMD ["/bin/bash"]' "$CACHE/bookworm-python3.11.tar" "$BASE" >/dev/null
  fi
fi
TORCH_INDEX=https://download.pytorch.org/whl/cpu
curl -fsS -m 10 -o /dev/null "$TORCH_INDEX/torch/" 2>/dev/null || TORCH_INDEX=https://pypi.org/simple
say "building $TAG from $BASE, torch from $TORCH_INDEX"
# --format docker keeps HEALTHCHECK (OCI images have none); host network for pip (no bridge is set up here);
# pip inside trusts what the host's pip trusts (a TLS-inspecting proxy's CA), as a build secret
SECRET=()
CERT=${PIP_CERT:-$(python3 -m pip config get global.cert 2>/dev/null || true)}
[ -n "$CERT" ] && [ -s "$CERT" ] && SECRET=(--secret "id=pip_cert,src=$CERT")
timeout 1800 "${PODMAN[@]}" build --format docker --network host "${SECRET[@]}" --build-arg "BASE=$BASE" \
  --build-arg "TORCH_INDEX=$TORCH_INDEX" -f deploy/Dockerfile -t "$TAG" . >"$WORK/build.log" 2>&1 \
  || { tail -40 "$WORK/build.log"; fail "podman build"; }
say "built"

# ---- 3. serve -------------------------------------------------------------------------------------------------
HP=$(free_port); GP=$(free_port); ZP=$(free_port)
mkdir -p "$WORK/cache" && chown 10001:10001 "$WORK/cache"
SERVE=m2occ-check-serve-$$
CONTAINERS+=("$SERVE")
T0=$SECONDS
"${PODMAN[@]}" "${RUN[@]}" -d --health-interval disable --name "$SERVE" --network host --read-only --tmpfs /tmp -v "$WORK/cache:/cache" \
  -e M2OCC_HOST=127.0.0.1 -e M2OCC_HTTP_PORT="$HP" -e M2OCC_GRPC_PORT="$GP" \
  -e M2OCC_ZENOH_LISTEN="tcp/127.0.0.1:$ZP" "$TAG" >/dev/null
LIVE_S=$(wait_http "http://127.0.0.1:$HP/healthz" 120) || { "${PODMAN[@]}" logs "$SERVE" 2>&1 | tail -30; fail "no /healthz"; }
if ! wait_http "http://127.0.0.1:$HP/readyz" 600 >/dev/null; then
  "${PODMAN[@]}" logs "$SERVE" 2>&1 | tail -30; fail "the container was not ready in 600 s"
fi
READY_S=$((SECONDS - T0))
# deploy/k8s/deployment.yaml's startupProbe allows 120 s to /healthz; readiness has no limit (it only routes)
say "serve: /healthz ${LIVE_S} s and ready (/readyz) ${READY_S} s after podman run (first start, empty cache)"
UID_IN=$("${PODMAN[@]}" exec "$SERVE" id -u)
[ "$UID_IN" = 10001 ] || fail "runs as uid $UID_IN, not 10001"
"${PODMAN[@]}" exec "$SERVE" sh -c 'touch /opt/venv/x 2>/dev/null' && fail "the root file system is writable"
"${PODMAN[@]}" exec "$SERVE" sh -c 'ls /cache | grep -q .' || fail "nothing was cached in /cache"
# the stage graphs exported at build time were read, not exported again (m2occ.model.inference.autoselect.cached_graphs)
"${PODMAN[@]}" exec "$SERVE" sh -c 'ls /cache/graphs/*/*.onnx 2>/dev/null | grep -q .' \
  && fail "the first start exported its stage graphs again (the image's prebuilt ones were not used)"
"$PY" - "$HP" "$SAMPLE" <<'EOF' || fail "predict"
import sys
from m2occ.client import Client, request_from_folder
with Client(url=f"http://127.0.0.1:{sys.argv[1]}") as c:
    res = c.predict(request_from_folder(sys.argv[2], drop=["CAM_BACK"], vehicle_id="veh-image"))
assert res.views["CAM_BACK"] == "reconstructed", res.views
print(f"[image_check] predict: 200, CAM_BACK {res.views['CAM_BACK']}, grid {list(res.labels.shape)}, "
      f"inference {res.timing_ms.get('inference', 0):.0f} ms")
EOF
IN_CONTAINER=$(curl -fsS "http://127.0.0.1:$HP/v1/model" | "$PY" -c 'import json,sys; m=json.load(sys.stdin); print(m["runtime"], m["precision"])')
"${PODMAN[@]}" healthcheck run "$SERVE" >/dev/null || fail "HEALTHCHECK"
say "serve: uid 10001, read-only root, HEALTHCHECK passes, runs $IN_CONTAINER"
"${PODMAN[@]}" stop -t 45 "$SERVE" >/dev/null
EXIT=$("${PODMAN[@]}" inspect --format '{{.State.ExitCode}}' "$SERVE")
[ "$EXIT" = 0 ] || fail "exit code $EXIT on SIGTERM"
# the host's own choice on this CPU: the same measurement from an empty cache
HHP=$(free_port); HGP=$(free_port)
M2OCC_CACHE_DIR="$WORK/host-cache" "$REPO/.venv/bin/m2occ" serve --host 127.0.0.1 --http-port "$HHP" \
  --grpc-port "$HGP" --no-zenoh >"$WORK/host-serve.log" 2>&1 &
HOST_PID=$!
wait_http "http://127.0.0.1:$HHP/readyz" 600 >/dev/null || { tail -20 "$WORK/host-serve.log"; fail "host serve"; }
ON_HOST=$(curl -fsS "http://127.0.0.1:$HHP/v1/model" | "$PY" -c 'import json,sys; m=json.load(sys.stdin); print(m["runtime"], m["precision"])')
kill "$HOST_PID"; wait "$HOST_PID" 2>/dev/null || true; HOST_PID=
# The same candidates (what the image's capabilities and accuracy records allow), and the same choice or, where
# the two differ, a near tie: auto times its candidates, and on a shared 2-core machine one candidate's timing
# varies by up to ~12 % between starts (seen: 1127 and 1251 ms), so candidates that close may swap; each side's
# pick must then be within 15 % of the other side's best.
"${PODMAN[@]}" logs "$SERVE" 2>&1 | grep '"auto: chosen"' >"$WORK/container-choice.log" || true
grep '"auto: chosen"' "$WORK/host-serve.log" >"$WORK/host-choice.log" || true
"$PY" - "$WORK/container-choice.log" "$WORK/host-choice.log" "$IN_CONTAINER" "$ON_HOST" <<'EOF' || fail "auto's choice"
import json, sys
def table(path):
    lines = [json.loads(x) for x in open(path) if x.startswith("{")]
    return {f"{r['runtime']} {r['precision']}": r["ms"] for r in json.loads(lines[-1]["table"])} if lines else {}
ours, host = table(sys.argv[1]), table(sys.argv[2])
pick, host_pick = sys.argv[3], sys.argv[4]
fmt = lambda t: ", ".join(f"{k} {v:.0f} ms" for k, v in sorted(t.items(), key=lambda kv: kv[1]))
print(f"[image_check] auto's timings: container {fmt(ours) or '(cached)'}; host {fmt(host) or '(cached)'}")
if pick != host_pick:
    assert ours and host and set(ours) == set(host), "not the same candidates"
    assert host[pick] <= 1.15 * min(host.values()) and ours[host_pick] <= 1.15 * min(ours.values()), \
        f"container picked {pick}, host {host_pick}: not a near tie"
    print(f"[image_check] a near tie: the container picked {pick}, the host {host_pick}")
EOF
say "serve: auto picks '$IN_CONTAINER' in the container, '$ON_HOST' on the host"

# ---- 4. score -------------------------------------------------------------------------------------------------
"$REPO/.venv/bin/m2occ" synth --n 6 --split val --out "$WORK/data" --width 320 --height 180 --no-progress >/dev/null
mkdir -p "$WORK/out" && chown 10001:10001 "$WORK/out"
SCORE=m2occ-check-score-$$
CONTAINERS+=("$SCORE")
SCORE_ARGS=(score --data /data --out /out --drop CAM_BACK --runtime eager --precision fp32 --no-progress)
"${PODMAN[@]}" "${RUN[@]}" -d --name "$SCORE" --network none --read-only --tmpfs /tmp -v "$WORK/data:/data:ro" \
  -v "$WORK/out:/out" "$TAG" "${SCORE_ARGS[@]}" >/dev/null
# killed once it has written its first sample
for _ in $(seq 1200); do
  [ "$(find "$WORK/out/samples" -name '*.json' 2>/dev/null | wc -l)" -ge 1 ] && break
  [ "$("${PODMAN[@]}" inspect --format '{{.State.Running}}' "$SCORE")" = true ] || break
  sleep 0.5
done
"${PODMAN[@]}" kill "$SCORE" >/dev/null 2>&1 || true
BEFORE=$(find "$WORK/out/samples" -name '*.json' 2>/dev/null | wc -l)
find "$WORK/out/samples" -name '*.json' -printf '%p %T@\n' 2>/dev/null | sort >"$WORK/before.txt"
"${PODMAN[@]}" rm -f "$SCORE" >/dev/null
[ "$BEFORE" -ge 1 ] && [ "$BEFORE" -lt 6 ] || fail "score was not killed mid-run ($BEFORE of 6 samples written)"
say "score: killed with $BEFORE of 6 samples written; resuming"
timeout 900 "${PODMAN[@]}" "${RUN[@]}" --name "$SCORE" --network none --read-only --tmpfs /tmp -v "$WORK/data:/data:ro" \
  -v "$WORK/out:/out" "$TAG" "${SCORE_ARGS[@]}" >"$WORK/score.log" 2>&1 || { tail -20 "$WORK/score.log"; fail "score"; }
"${PODMAN[@]}" rm -f "$SCORE" >/dev/null
# resumed: what the killed run wrote is kept (verified, not written again)
while read -r path stamp; do
  [ "$(find "$path" -printf '%T@')" = "$stamp" ] || fail "score wrote $path again instead of resuming"
done <"$WORK/before.txt"
timeout 300 "${PODMAN[@]}" "${RUN[@]}" --rm --network none -v "$WORK/out:/out" "$TAG" score-merge --out /out >/dev/null
[ -s "$WORK/out/results.json" ] || fail "no results.json in the mounted folder"
"$REPO/.venv/bin/m2occ" score --data "$WORK/data" --out "$WORK/host-out" --drop CAM_BACK --runtime eager \
  --precision fp32 --no-progress >/dev/null
"$REPO/.venv/bin/m2occ" score-merge --out "$WORK/host-out" >/dev/null
"$PY" - "$WORK/out/results.json" "$WORK/host-out/results.json" <<'EOF' || fail "score's results differ from the host's"
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
def metrics(r):
    rows = r.get("settings") or r.get("rows") or [r]
    return [(k, v) for row in rows for k, v in sorted(row.items()) if k in ("iou", "miou", "IoU", "mIoU")]
ma, mb = metrics(a), metrics(b)
assert ma and len(ma) == len(mb), (ma, mb)
for (k, x), (_, y) in zip(ma, mb):
    assert abs(x - y) <= 0.01, (k, x, y)
print("[image_check] score: results.json in the mounted folder;", ", ".join(f"{k} {x:.2f} (host {y:.2f})"
      for (k, x), (_, y) in zip(ma, mb)))
EOF

# ---- 5. size --------------------------------------------------------------------------------------------------
SIZE=$("${PODMAN[@]}" image inspect --format '{{.Size}}' "$TAG")
say "image $TAG: $((SIZE / 1000000)) MB (base $BASE, torch from $TORCH_INDEX); its layers:"
"${PODMAN[@]}" history --format '{{.Size}}\t{{.CreatedBy}}' "$TAG" | cut -c1-150 | sed 's/^/    /'
say "passed in $((SECONDS - START)) s"
