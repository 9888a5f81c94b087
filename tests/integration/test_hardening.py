"""Hostile clients on every transport, against a real ``m2occ serve``: half-open connections, the connection cap,
stalled bodies, gRPC connections that never speak, and client certificates (mTLS) on REST and gRPC."""

from __future__ import annotations

import datetime
import ipaddress
import socket
import ssl
import time
from pathlib import Path

import grpc
import httpx
import pytest

from m2occ.client import Client
from m2occ.client.errors import M2OccClientError
from tests.integration.server_helpers import Server, metric, wait_for

pytestmark = pytest.mark.timeout(300)


def _open(port: int, payload: bytes) -> socket.socket:
    s = socket.create_connection(("127.0.0.1", port), timeout=30)
    if payload:
        s.sendall(payload)
    return s


def _closed_by_server(s: socket.socket) -> bool:
    """True once the server has closed ``s`` (EOF or reset; a 408 may come first), without blocking."""
    s.setblocking(False)
    try:
        while True:
            data = s.recv(4096)
            if not data:
                return True
    except BlockingIOError:
        return False
    except OSError:
        return True


def test_half_open_connections_are_closed_by_the_header_timeout(tiny_ckpt):
    n, timeout = 800, 2.0
    with Server(tiny_ckpt, "--http-header-timeout", str(timeout)) as s:
        socks = [_open(s.http_port, b"POST /v1/occupancy HTTP/1.1\r\nHost: x\r\n") for _ in range(n)]
        opened = time.monotonic()
        # A real request is answered while they hang.
        answered = httpx.get(s.url + "/v1/model", timeout=30)
        assert answered.status_code == 200
        wait_for(lambda: all(_closed_by_server(x) for x in socks), timeout=timeout + 30)
        closed_after = time.monotonic() - opened
        assert closed_after >= timeout * 0.9  # not before the timeout (the sockets were opened within it)
        assert metric(s.url, 'm2occ_http_read_timeouts_total{phase="headers"}', 0.0) >= n
        for x in socks:
            x.close()
        assert httpx.get(s.url + "/readyz").status_code == 200


def test_a_stalled_body_is_closed_with_408_and_a_slow_one_is_not(tiny_ckpt):
    with Server(tiny_ckpt, "--http-header-timeout", "1.5") as s:
        stalled = _open(s.http_port, b"POST /v1/occupancy HTTP/1.1\r\nHost: x\r\ncontent-type: application/json\r\n"
                                     b"content-length: 1000\r\n\r\n{\"cameras\": ")
        stalled.settimeout(30)
        reply = stalled.recv(4096)
        assert reply.startswith(b"HTTP/1.1 408")
        assert metric(s.url, 'm2occ_http_read_timeouts_total{phase="body"}', 0.0) == 1
        # A request whose headers arrive byte by byte within the timeout is served.
        slow = _open(s.http_port, b"")
        for ch in b"GET /healthz HTTP/1.1\r\nHost: x\r\n\r\n":
            slow.sendall(bytes([ch]))
        slow.settimeout(30)
        assert slow.recv(4096).startswith(b"HTTP/1.1 200")


def test_connections_beyond_the_cap_get_503(tiny_ckpt):
    with Server(tiny_ckpt, "--max-connections", "3", "--http-header-timeout", "60") as s:
        held = [_open(s.http_port, b"") for _ in range(3)]
        wait_for(lambda: httpx.get(s.url + "/healthz", timeout=10).status_code == 503, timeout=20)
        for x in held:
            x.close()
        wait_for(lambda: httpx.get(s.url + "/healthz", timeout=10).status_code == 200, timeout=20)


def test_grpc_connections_that_never_handshake_are_closed(tiny_ckpt):
    with Server(tiny_ckpt, "--http-header-timeout", "1.5") as s:
        silent = [_open(s.grpc_port, b"") for _ in range(20)]
        wait_for(lambda: all(_closed_by_server(x) for x in silent), timeout=30)
        with grpc.insecure_channel(s.grpc_target) as ch:  # and a real client is served
            grpc.channel_ready_future(ch).result(timeout=20)


def test_refused_grpc_calls_never_decode_their_message(tiny_ckpt):
    """Refusals are decided before the message is read: garbage without the token is UNAUTHENTICATED, not
    INVALID_ARGUMENT (which would mean it was decoded first)."""
    with Server(tiny_ckpt, env={"M2OCC_AUTH_TOKEN": "s3cret"}) as s, grpc.insecure_channel(s.grpc_target) as ch:
        for method in ("/m2occ.v1.OccupancyService/Predict", "/inference.GRPCInferenceService/ModelInfer"):
            with pytest.raises(grpc.RpcError) as e:
                ch.unary_unary(method)(b"\xff\xfe garbage", timeout=10)
            assert e.value.code() == grpc.StatusCode.UNAUTHENTICATED, method
            with pytest.raises(grpc.RpcError) as e:
                ch.unary_unary(method)(b"\xff\xfe garbage", timeout=10, metadata=(("authorization", "Bearer s3cret"),))
            assert e.value.code() == grpc.StatusCode.INVALID_ARGUMENT, method


# ---- mTLS -------------------------------------------------------------------------------------------------
def _pki(folder: Path) -> dict[str, Path]:
    """A CA, a server certificate for 127.0.0.1, client certificates (good, second good, expired, other CA)."""
    from cryptography import x509
    from cryptography.hazmat.primitives import hashes, serialization
    from cryptography.hazmat.primitives.asymmetric import ec
    from cryptography.x509.oid import ExtendedKeyUsageOID, NameOID

    now = datetime.datetime.now(datetime.UTC)
    out: dict[str, Path] = {}

    def write(name: str, cert, key) -> None:
        out[name] = folder / f"{name}.pem"
        out[name].write_bytes(cert.public_bytes(serialization.Encoding.PEM))
        out[name + "-key"] = folder / f"{name}-key.pem"
        out[name + "-key"].write_bytes(key.private_bytes(serialization.Encoding.PEM, serialization.PrivateFormat.PKCS8,
                                                         serialization.NoEncryption()))

    def ca(cn: str):
        key = ec.generate_private_key(ec.SECP256R1())
        name = x509.Name([x509.NameAttribute(NameOID.COMMON_NAME, cn)])
        cert = (x509.CertificateBuilder().subject_name(name).issuer_name(name).public_key(key.public_key())
                .serial_number(x509.random_serial_number()).not_valid_before(now - datetime.timedelta(days=1))
                .not_valid_after(now + datetime.timedelta(days=1))
                .add_extension(x509.BasicConstraints(ca=True, path_length=None), critical=True)
                .sign(key, hashes.SHA256()))
        return cert, key

    def leaf(issuer, cn: str, server: bool, days=(-1, 1)):
        ca_cert, ca_key = issuer
        key = ec.generate_private_key(ec.SECP256R1())
        b = (x509.CertificateBuilder().subject_name(x509.Name([x509.NameAttribute(NameOID.COMMON_NAME, cn)]))
             .issuer_name(ca_cert.subject).public_key(key.public_key()).serial_number(x509.random_serial_number())
             .not_valid_before(now + datetime.timedelta(days=days[0]))
             .not_valid_after(now + datetime.timedelta(days=days[1]))
             .add_extension(x509.ExtendedKeyUsage([ExtendedKeyUsageOID.SERVER_AUTH if server
                                                   else ExtendedKeyUsageOID.CLIENT_AUTH]), critical=False))
        if server:
            b = b.add_extension(x509.SubjectAlternativeName([x509.IPAddress(ipaddress.ip_address("127.0.0.1"))]),
                                critical=False)
        return b.sign(ca_key, hashes.SHA256()), key

    root, other = ca("m2occ test CA"), ca("another CA")
    write("ca", *root)
    write("server", *leaf(root, "127.0.0.1", True))
    write("vehicle-1", *leaf(root, "vehicle-1", False))
    write("vehicle-2", *leaf(root, "vehicle-2", False))
    write("expired", *leaf(root, "vehicle-1", False, days=(-3, -1)))
    write("stranger", *leaf(other, "vehicle-1", False))
    return out


@pytest.fixture(scope="module")
def mtls_server(tiny_ckpt, tmp_path_factory):
    pki = _pki(tmp_path_factory.mktemp("pki"))
    s = Server(tiny_ckpt, "--tls-cert", str(pki["server"]), "--tls-key", str(pki["server-key"]),
               "--tls-client-ca", str(pki["ca"]), "--allowed-clients", "vehicle-1", wait_ready=False)
    try:
        ctx = ssl.create_default_context(cafile=str(pki["ca"]))
        ctx.load_cert_chain(pki["vehicle-1"], pki["vehicle-1-key"])
        wait_for(lambda: _ready(s, ctx), timeout=90, step=0.2)
        yield s, pki
    finally:
        s.kill()


def _ready(s: Server, ctx: ssl.SSLContext) -> bool:
    try:
        return httpx.get(s.url + "/readyz", verify=ctx, timeout=5).status_code == 200
    except httpx.HTTPError:
        return False


def _rest(s: Server, pki, who: str | None, sample_req):
    with Client(s.url, tls_ca=str(pki["ca"]), cert=who and str(pki[who]), key=who and str(pki[who + "-key"]),
                retry=None, timeout=20) as c:
        return c.predict(sample_req)


def _grpc(s: Server, pki, who: str | None, sample_req):
    with Client(grpc=s.grpc_target, tls_ca=str(pki["ca"]), cert=who and str(pki[who]),
                key=who and str(pki[who + "-key"]), retry=None, timeout=20) as c:
        return c.predict(sample_req)


@pytest.mark.parametrize("call", [_rest, _grpc], ids=["rest", "grpc"])
def test_mtls_good_certificate_is_served(mtls_server, sample_req, call):
    s, pki = mtls_server
    assert call(s, pki, "vehicle-1", sample_req).views["CAM_BACK"] == "reconstructed"


@pytest.mark.parametrize("who", [None, "stranger", "expired"], ids=["no-cert", "other-ca", "expired"])
def test_mtls_refuses_at_the_handshake_on_rest(mtls_server, who):
    s, pki = mtls_server
    ctx = ssl.create_default_context(cafile=str(pki["ca"]))
    if who:
        ctx.load_cert_chain(pki[who], pki[who + "-key"])
    with pytest.raises((ssl.SSLError, ConnectionError, OSError)):  # the TLS layer, before any HTTP
        with socket.create_connection(("127.0.0.1", s.http_port), timeout=10) as raw:
            with ctx.wrap_socket(raw, server_hostname="127.0.0.1") as tls:
                tls.sendall(b"GET /healthz HTTP/1.1\r\nHost: x\r\n\r\n")
                if not tls.recv(1024):  # TLS 1.3 reports a refused client certificate on the first read
                    raise ConnectionError("closed by the server")


@pytest.mark.parametrize("who", [None, "stranger", "expired"], ids=["no-cert", "other-ca", "expired"])
def test_mtls_refuses_at_the_handshake_on_grpc(mtls_server, sample_req, who):
    s, pki = mtls_server
    with pytest.raises(M2OccClientError) as e:
        _grpc(s, pki, who, sample_req)
    assert e.value.status == "UNAVAILABLE"  # the channel never connects


@pytest.mark.parametrize("call", [_rest, _grpc], ids=["rest", "grpc"])
def test_mtls_allow_list_refuses_other_identities(mtls_server, sample_req, call):
    s, pki = mtls_server
    with pytest.raises(M2OccClientError) as e:
        call(s, pki, "vehicle-2", sample_req)
    assert e.value.status in (403, "PERMISSION_DENIED")
    assert "vehicle-2" in e.value.message


def test_mtls_identity_is_in_the_log(mtls_server, sample_req):
    s, pki = mtls_server
    for call in (_rest, _grpc):
        before = len(s.stderr_lines)
        call(s, pki, "vehicle-1", sample_req)
        wait_for(lambda b=before: any('"client": "vehicle-1"' in line and "predicted" in line
                                      for line in s.stderr_lines[b:]), 10)


def test_settings_refuse_mtls_without_tls(tiny_ckpt, tmp_path):
    import subprocess
    import sys

    r = subprocess.run([sys.executable, "-m", "m2occ.cli", "serve", "--tls-client-ca", str(tmp_path / "ca.pem")],
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 2 and "tls_client_ca" in r.stderr and "Traceback" not in r.stderr
    assert len(r.stderr.strip().splitlines()) == 1


