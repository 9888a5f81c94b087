"""Why a Zenoh mutual-TLS link will not open, said before Zenoh tries (it reports every refused handshake as
"Timeout!").

``file_problem`` reads the three PEM files with ``cryptography``: each must parse, the key must be the
certificate's, both certificates must be valid now, and the certificate must be issued by the CA. ``probe`` then
makes one TLS handshake with the router at a ``tls/host:port`` endpoint, as Zenoh will, and names what fails: no
router there, the router's certificate not issued by this CA or not valid for the host, or the router refusing
this certificate (another CA's, expired, none). The service and the monitor log either at error level, one line
with the endpoint and the certificate's subject.
"""

from __future__ import annotations

import datetime
import logging
import socket
import ssl
from pathlib import Path

from m2occ.fleet.zenoh import ZenohTLS

PROBE_TIMEOUT_S = 5.0


def subject(cert_path: str) -> str:
    """The certificate's subject as RFC 4514 text (``CN=m2occ-serve``), or the path when it does not parse."""
    try:
        from cryptography import x509

        return x509.load_pem_x509_certificate(Path(cert_path).read_bytes()).subject.rfc4514_string()
    except Exception:  # noqa: BLE001 - only a label for a message; file_problem says what is wrong
        return cert_path


def common_name(cert_path: str) -> str:
    """The certificate's common name, or "" when it has none or does not parse."""
    try:
        from cryptography import x509
        from cryptography.x509.oid import NameOID

        names = x509.load_pem_x509_certificate(Path(cert_path).read_bytes()).subject.get_attributes_for_oid(
            NameOID.COMMON_NAME)
        return str(names[0].value) if names else ""
    except Exception:  # noqa: BLE001 - a default only; file_problem says what is wrong with the file
        return ""


def _validity(cert, what: str, now: datetime.datetime) -> str | None:
    if now < cert.not_valid_before_utc:
        return f"{what} is not valid before {cert.not_valid_before_utc:%Y-%m-%d %H:%M} UTC"
    if now > cert.not_valid_after_utc:
        return f"{what} expired on {cert.not_valid_after_utc:%Y-%m-%d %H:%M} UTC"
    return None


def file_problem(tls: ZenohTLS, now: datetime.datetime | None = None) -> str | None:
    """What is wrong with the mTLS files (one line, naming the file), or None."""
    from cryptography import x509
    from cryptography.exceptions import InvalidSignature
    from cryptography.hazmat.primitives import serialization
    from cryptography.hazmat.primitives.asymmetric import ec, padding, rsa

    now = now or datetime.datetime.now(datetime.UTC)
    loaded = {}
    for what, path in (("root CA", tls.root_ca), ("certificate", tls.cert)):
        try:
            loaded[what] = x509.load_pem_x509_certificate(Path(path).read_bytes())
        except OSError as exc:
            return f"{what} {path}: {exc.strerror or exc}"
        except ValueError:
            return f"{what} {path}: not a PEM certificate"
    try:
        key = serialization.load_pem_private_key(Path(tls.key).read_bytes(), password=None)
    except OSError as exc:
        return f"key {tls.key}: {exc.strerror or exc}"
    except (ValueError, TypeError):
        return f"key {tls.key}: not an unencrypted PEM private key"
    ca, cert = loaded["root CA"], loaded["certificate"]
    if key.public_key().public_numbers() != cert.public_key().public_numbers():
        return f"key {tls.key} is not the key of certificate {tls.cert}"
    for what, c, path in (("root CA", ca, tls.root_ca), ("certificate", cert, tls.cert)):
        if (problem := _validity(c, f"{what} {path} ({c.subject.rfc4514_string()})", now)) is not None:
            return problem
    issued = cert.issuer == ca.subject
    if issued:
        try:
            pub = ca.public_key()
            if isinstance(pub, ec.EllipticCurvePublicKey):
                pub.verify(cert.signature, cert.tbs_certificate_bytes, ec.ECDSA(cert.signature_hash_algorithm))
            elif isinstance(pub, rsa.RSAPublicKey):
                pub.verify(cert.signature, cert.tbs_certificate_bytes, padding.PKCS1v15(), cert.signature_hash_algorithm)
        except InvalidSignature:
            issued = False
    if not issued:
        return (f"certificate {tls.cert} ({cert.subject.rfc4514_string()}) is not issued by the root CA {tls.root_ca} "
                f"({ca.subject.rfc4514_string()}; the certificate's issuer is {cert.issuer.rfc4514_string()})")
    return None


def _host_port(endpoint: str) -> tuple[str, int] | None:
    """(host, port) of ``tls/host:port`` (``[v6]:port`` too), None for another scheme or form."""
    scheme, _, rest = endpoint.partition("/")
    rest = rest.split("#", 1)[0].split("?", 1)[0]
    host, sep, port = rest.rpartition(":")
    if scheme != "tls" or not sep or not port.isdigit():
        return None
    return host.strip("[]"), int(port)


def probe(endpoint: str, tls: ZenohTLS, timeout: float = PROBE_TIMEOUT_S) -> str | None:
    """Why a mutual-TLS link to the router at ``endpoint`` (``tls/host:port``) cannot open, or None when the
    router took this certificate (or ``endpoint`` is no ``tls/`` endpoint to connect to)."""
    hp = _host_port(endpoint)
    if hp is None or hp[0] in ("0.0.0.0", "::", ""):
        return None
    host, port = hp
    ctx = ssl.SSLContext(ssl.PROTOCOL_TLS_CLIENT)
    ctx.load_verify_locations(tls.root_ca)
    ctx.load_cert_chain(tls.cert, tls.key)
    try:
        sock = socket.create_connection((host, port), timeout=timeout)
    except OSError as exc:
        return f"no router answers at {host}:{port} ({exc.strerror or exc})"
    try:
        with ctx.wrap_socket(sock, server_hostname=host) as s:
            # TLS 1.3: the router checks the client's certificate after the handshake; its refusal is an alert on
            # the first read. A router that took it waits for Zenoh's first message instead: the read times out.
            s.settimeout(min(timeout, 1.0))
            try:
                s.recv(1)
            except TimeoutError:
                return None
            return None  # it spoke (or closed cleanly): the link was accepted
    except ssl.SSLCertVerificationError as exc:
        if exc.verify_code == 62:  # X509_V_ERR_HOSTNAME_MISMATCH
            return f"the router's certificate is not valid for {host} (name mismatch: {exc.verify_message})"
        if exc.verify_code == 10:
            return "the router's certificate has expired"
        return (f"the router's certificate is not issued by the root CA {tls.root_ca} (wrong CA: "
                f"{exc.verify_message})")
    except ssl.SSLError as exc:
        reason = (exc.reason or str(exc)).lower().replace("_", " ")
        if "expired" in reason:
            why = "this certificate has expired"
        elif "unknown ca" in reason or "decrypt" in reason or "bad certificate" in reason:
            why = "this certificate is not issued by the router's CA (wrong CA)"
        elif "certificate required" in reason:
            why = "it requires a client certificate"
        else:
            why = reason
        return f"the router refused the TLS link: {why} ({exc.reason})"
    except OSError as exc:
        return f"the router closed the TLS link ({exc.strerror or exc}): it refused this certificate"


def report_links(endpoints: list[str], tls: ZenohTLS, logger: logging.Logger) -> str | None:
    """``probe`` each endpoint and log, at error level, one line per link that cannot open: the endpoint, the
    certificate's subject, the reason. Returns the last ``"<endpoint>: <reason>"`` (None when every link opens)."""
    problem = None
    for ep in endpoints:
        reason = probe(ep, tls)
        if reason is not None:
            who = subject(tls.cert)
            logger.error(f"zenoh: cannot open the link to {ep} as {who}: {reason}",
                         extra={"endpoint": ep, "subject": who, "reason": reason})
            problem = f"{ep}: {reason}"
    return problem
